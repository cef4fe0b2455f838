format: 1
name: dag-10x20-seed2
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
- name: L1-1
  kind: fix
  origin: [3316, 1138]
  duration: 300
  requires: {arm: 1}
- name: L1-2
  kind: fix
  origin: [2620, 1270]
  duration: 280
  requires: {arm: 1}
- name: L1-3
  kind: lift
  origin: [2925, 217]
  duration: 390
  requires: {capacity: 1300, forklift: 1}
- name: L1-4
  kind: haul
  origin: [3044, 264]
  destination: [3036, 205]
  duration: 110
  requires: {capacity: 1000}
- name: L1-5
  kind: haul
  origin: [890, 540]
  destination: [1446, 865]
  duration: 60
  requires: {capacity: 1200}
- name: L2-1
  kind: fix
  origin: [3268, 1631]
  duration: 290
  requires: {arm: 1}
- name: L2-2
  kind: scan
  origin: [2708, 241]
  duration: 140
  requires: {sensor: 1}
- name: L2-3
  kind: fix
  origin: [3142, 1619]
  duration: 170
  requires: {arm: 1}
- name: L2-4
  kind: fix
  origin: [4014, 738]
  duration: 210
  requires: {arm: 1}
- name: L2-5
  kind: haul
  origin: [2132, 1428]
  destination: [1750, 1626]
  duration: 100
  requires: {capacity: 1500}
- name: L3-1
  kind: scan
  origin: [4364, 192]
  duration: 100
  requires: {sensor: 1}
- name: L3-2
  kind: lift
  origin: [1045, 2855]
  duration: 250
  requires: {capacity: 1200, forklift: 1}
- name: L3-3
  kind: haul
  origin: [3889, 2876]
  destination: [4269, 2700]
  duration: 100
  requires: {capacity: 1000}
- name: L3-4
  kind: lift
  origin: [1617, 2177]
  duration: 210
  requires: {capacity: 1900, forklift: 1}
- name: L3-5
  kind: scan
  origin: [2368, 2762]
  duration: 110
  requires: {sensor: 1}
- name: L4-1
  kind: lift
  origin: [4216, 1963]
  duration: 320
  requires: {capacity: 2800, forklift: 1}
- name: L4-2
  kind: haul
  origin: [3774, 926]
  destination: [3978, 658]
  duration: 90
  requires: {capacity: 1000}
- name: L4-3
  kind: fix
  origin: [2372, 190]
  duration: 160
  requires: {arm: 1}
- name: L4-4
  kind: fix
  origin: [827, 1781]
  duration: 150
  requires: {arm: 1}
- name: L4-5
  kind: lift
  origin: [2007, 660]
  duration: 290
  requires: {capacity: 1600, forklift: 1}
precedence:
- [L1-4, L2-1]
- [L1-4, L2-2]
- [L1-5, L2-3]
- [L1-1, L2-4]
- [L1-4, L2-4]
- [L1-2, L2-5]
- [L2-2, L3-1]
- [L2-3, L3-1]
- [L2-4, L3-1]
- [L2-2, L3-2]
- [L2-5, L3-2]
- [L2-1, L3-3]
- [L2-5, L3-3]
- [L1-2, L3-3]
- [L2-5, L3-4]
- [L2-1, L3-5]
- [L2-2, L3-5]
- [L2-3, L3-5]
- [L1-2, L3-5]
- [L3-5, L4-1]
- [L1-2, L4-1]
- [L3-2, L4-2]
- [L3-2, L4-3]
- [L3-1, L4-4]
- [L3-4, L4-5]
