format: 1
name: rare-10x20-seed2
traits: [capacity, arm, weld, scan, lift]
map:
  bounds: [0, 0, 4500, 3000]
  obstacles:
  - rect: [305, 336, 166, 195]
  - rect: [332, 694, 200, 240]
  - rect: [260, 1089, 282, 158]
  - rect: [277, 1460, 196, 234]
  - rect: [296, 1871, 252, 251]
  - rect: [258, 2253, 291, 296]
  - rect: [698, 292, 156, 178]
  - rect: [691, 663, 254, 284]
  - rect: [653, 1055, 287, 289]
  - rect: [671, 1464, 255, 166]
  - rect: [693, 1862, 217, 283]
  - rect: [1099, 296, 218, 211]
  - rect: [1067, 659, 221, 280]
  - rect: [1112, 1462, 161, 275]
  - rect: [1093, 1902, 245, 201]
  - rect: [1106, 2255, 189, 165]
  - rect: [1467, 324, 237, 218]
  - rect: [1486, 1052, 254, 297]
  - rect: [1461, 1467, 268, 211]
  - rect: [1510, 1924, 224, 177]
  - rect: [1567, 2373, 164, 153]
  - rect: [1908, 290, 192, 218]
  - rect: [1875, 720, 244, 226]
  - rect: [1976, 1090, 158, 236]
  - rect: [1887, 1451, 232, 295]
  - rect: [1850, 1852, 298, 233]
  - rect: [1869, 2258, 222, 290]
  - rect: [2320, 251, 155, 194]
  - rect: [2263, 1190, 274, 158]
  - rect: [2277, 1455, 188, 198]
  - rect: [2250, 1925, 300, 205]
  - rect: [2260, 2269, 229, 281]
  - rect: [2686, 259, 181, 266]
  - rect: [2703, 673, 242, 251]
  - rect: [2651, 1097, 295, 252]
  - rect: [2654, 1489, 235, 254]
  - rect: [2732, 1982, 177, 166]
  - rect: [3050, 337, 286, 187]
  - rect: [3050, 650, 297, 294]
  - rect: [3093, 1124, 188, 156]
  - rect: [3116, 2279, 217, 239]
  - rect: [3537, 767, 211, 156]
  - rect: [3553, 1533, 156, 167]
  - rect: [3485, 1884, 179, 234]
  - rect: [3573, 2371, 165, 153]
  - rect: [3862, 266, 251, 214]
  - rect: [3928, 1069, 220, 167]
  - rect: [3855, 1501, 292, 215]
  - rect: [3858, 1890, 204, 245]
  - rect: [3900, 2277, 220, 230]
robot_types:
  rover:
    speed: 6
    traits: {capacity: 600, arm: 1}
  hauler:
    speed: 4
    traits: {capacity: 2000}
  welder:
    speed: 3
    traits: {weld: 1}
  scanner:
    speed: 8
    traits: {scan: 1}
  crane:
    speed: 2
    traits: {lift: 1}
robots:
- name: welder1
  type: welder
  start: [3112, 2748]
- name: welder2
  type: welder
  start: [1761, 1111]
- name: scanner1
  type: scanner
  start: [3132, 2748]
- name: scanner2
  type: scanner
  start: [1781, 1111]
- name: crane1
  type: crane
  start: [3152, 2748]
- name: crane2
  type: crane
  start: [1801, 1111]
- name: rover1
  type: rover
  start: [3172, 2748]
- name: hauler1
  type: hauler
  start: [1821, 1111]
- name: rover2
  type: rover
  start: [3112, 2768]
- name: rover3
  type: rover
  start: [1761, 1131]
tasks:
- name: T1
  kind: survey_lift
  origin: [2524, 2728]
  duration: 310
  requires: {scan: 1, lift: 1}
- name: T2
  kind: repair
  origin: [890, 540]
  duration: 130
  requires: {arm: 1, capacity: 200}
- name: T3
  kind: survey_lift
  origin: [4318, 2256]
  duration: 180
  requires: {scan: 1, lift: 1}
- name: T4
  kind: bridge
  origin: [3082, 2176]
  duration: 470
  requires: {scan: 1, weld: 1, lift: 1}
- name: T5
  kind: survey_lift
  origin: [1077, 1804]
  duration: 200
  requires: {scan: 1, lift: 1}
- name: T6
  kind: survey_lift
  origin: [2890, 141]
  duration: 340
  requires: {scan: 1, lift: 1}
- name: T7
  kind: survey_lift
  origin: [1282, 590]
  duration: 330
  requires: {scan: 1, lift: 1}
- name: T8
  kind: carry
  origin: [4014, 738]
  destination: [2253, 1070]
  duration: 170
  requires: {capacity: 500}
- name: T9
  kind: girder
  origin: [1061, 1422]
  duration: 460
  requires: {weld: 1, lift: 1}
- name: T10
  kind: repair
  origin: [2763, 2752]
  duration: 190
  requires: {arm: 1, capacity: 50}
- name: T11
  kind: repair
  origin: [1559, 228]
  duration: 280
  requires: {arm: 1, capacity: 350}
- name: T12
  kind: repair
  origin: [68, 104]
  duration: 340
  requires: {arm: 1, capacity: 100}
- name: T13
  kind: repair
  origin: [702, 1661]
  duration: 220
  requires: {arm: 1, capacity: 350}
- name: T14
  kind: bridge
  origin: [4435, 2589]
  duration: 470
  requires: {scan: 1, weld: 1, lift: 1}
- name: T15
  kind: repair
  origin: [1547, 745]
  duration: 260
  requires: {arm: 1, capacity: 200}
- name: T16
  kind: carry
  origin: [1864, 703]
  destination: [863, 516]
  duration: 100
  requires: {capacity: 800}
- name: T17
  kind: carry
  origin: [3269, 277]
  destination: [2350, 148]
  duration: 180
  requires: {capacity: 1200}
- name: T18
  kind: girder
  origin: [1022, 1478]
  duration: 340
  requires: {weld: 1, lift: 1}
- name: T19
  kind: repair
  origin: [2368, 2762]
  duration: 220
  requires: {arm: 1, capacity: 350}
- name: T20
  kind: repair
  origin: [4184, 725]
  duration: 200
  requires: {arm: 1, capacity: 100}
