format: 1
name: chains-10x20-seed2
traits: [capacity, forklift, arm, sensor]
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
  loader:
    speed: 4
    traits: {capacity: 3000, forklift: 1}
  rover:
    speed: 7
    traits: {capacity: 800, arm: 1}
  scout:
    speed: 10
    traits: {arm: 1, sensor: 1}
robots:
- name: loader1
  type: loader
  start: [785, 90]
- name: rover1
  type: rover
  start: [805, 90]
- name: scout1
  type: scout
  start: [825, 90]
- name: scout2
  type: scout
  start: [845, 90]
- name: loader2
  type: loader
  start: [785, 110]
- name: loader3
  type: loader
  start: [805, 110]
- name: rover2
  type: rover
  start: [825, 110]
- name: rover3
  type: rover
  start: [845, 110]
- name: scout3
  type: scout
  start: [785, 130]
- name: scout4
  type: scout
  start: [805, 130]
tasks:
- name: A1
  kind: fix
  origin: [3316, 1138]
  duration: 300
  requires: {arm: 1}
- name: A2
  kind: fix
  origin: [3432, 1029]
  duration: 280
  requires: {arm: 1}
- name: A3
  kind: lift
  origin: [3644, 424]
  duration: 390
  requires: {capacity: 1300, forklift: 1}
- name: A4
  kind: haul
  origin: [3893, 108]
  destination: [3880, 170]
  duration: 110
  requires: {capacity: 1000}
- name: A5
  kind: lift
  origin: [4332, 657]
  duration: 220
  requires: {capacity: 1300, forklift: 1}
- name: A6
  kind: haul
  origin: [3688, 1144]
  destination: [4084, 1450]
  duration: 60
  requires: {capacity: 1200}
- name: A7
  kind: haul
  origin: [4093, 1405]
  destination: [4215, 1961]
  duration: 70
  requires: {capacity: 800}
- name: B1
  kind: scan
  origin: [1077, 1804]
  duration: 60
  requires: {sensor: 1}
- name: B2
  kind: scan
  origin: [1278, 1163]
  duration: 130
  requires: {sensor: 1}
- name: B3
  kind: haul
  origin: [975, 734]
  destination: [960, 1208]
  duration: 70
  requires: {capacity: 1500}
- name: B4
  kind: lift
  origin: [541, 361]
  duration: 290
  requires: {capacity: 2700, forklift: 1}
- name: B5
  kind: fix
  origin: [995, 711]
  duration: 230
  requires: {arm: 1}
- name: B6
  kind: fix
  origin: [621, 1374]
  duration: 130
  requires: {arm: 1}
- name: B7
  kind: lift
  origin: [973, 1857]
  duration: 250
  requires: {capacity: 1000, forklift: 1}
- name: C1
  kind: lift
  origin: [4005, 700]
  duration: 400
  requires: {capacity: 1500, forklift: 1}
- name: C2
  kind: scan
  origin: [3486, 783]
  duration: 110
  requires: {sensor: 1}
- name: C3
  kind: haul
  origin: [3924, 1468]
  destination: [4286, 2054]
  duration: 80
  requires: {capacity: 800}
- name: C4
  kind: fix
  origin: [4257, 1607]
  duration: 190
  requires: {arm: 1}
- name: C5
  kind: lift
  origin: [3771, 1084]
  duration: 210
  requires: {capacity: 1600, forklift: 1}
- name: C6
  kind: lift
  origin: [3573, 1404]
  duration: 210
  requires: {capacity: 1900, forklift: 1}
precedence:
- [A1, A2]
- [A2, A3]
- [A3, A4]
- [A4, A5]
- [A5, A6]
- [A6, A7]
- [B1, B2]
- [B2, B3]
- [B3, B4]
- [B4, B5]
- [B5, B6]
- [B6, B7]
- [C1, C2]
- [C2, C3]
- [C3, C4]
- [C4, C5]
- [C5, C6]
