format: 1
name: dag-20x40-seed1
traits: [capacity, forklift, arm, sensor]
map:
  bounds: [0, 0, 6500, 4333]
  obstacles:
  - rect: [251, 251, 264, 293]
  - rect: [255, 1122, 281, 213]
  - rect: [254, 1451, 247, 232]
  - rect: [270, 1873, 276, 231]
  - rect: [266, 2298, 168, 195]
  - rect: [334, 2668, 207, 210]
  - rect: [259, 3060, 152, 263]
  - rect: [350, 3452, 167, 298]
  - rect: [748, 269, 194, 231]
  - rect: [693, 652, 198, 296]
  - rect: [689, 1094, 214, 244]
  - rect: [664, 1450, 266, 288]
  - rect: [657, 1855, 281, 219]
  - rect: [657, 2263, 266, 278]
  - rect: [707, 2662, 202, 276]
  - rect: [650, 3055, 298, 263]
  - rect: [1082, 256, 264, 268]
  - rect: [1067, 1168, 222, 162]
  - rect: [1103, 2250, 243, 191]
  - rect: [1096, 2685, 188, 258]
  - rect: [1106, 3126, 220, 182]
  - rect: [1500, 720, 156, 222]
  - rect: [1507, 1051, 236, 239]
  - rect: [1528, 1460, 218, 288]
  - rect: [1525, 2337, 190, 187]
  - rect: [1456, 2651, 281, 275]
  - rect: [1547, 3480, 172, 206]
  - rect: [1871, 299, 262, 176]
  - rect: [1881, 697, 245, 189]
  - rect: [1924, 1071, 204, 245]
  - rect: [1861, 1472, 226, 248]
  - rect: [1887, 2259, 162, 272]
  - rect: [1864, 2771, 282, 179]
  - rect: [1890, 3058, 172, 188]
  - rect: [1852, 3475, 289, 265]
  - rect: [2259, 289, 169, 206]
  - rect: [2264, 698, 236, 218]
  - rect: [2268, 1493, 236, 205]
  - rect: [2255, 1877, 172, 166]
  - rect: [2339, 2282, 176, 197]
  - rect: [2365, 2653, 170, 296]
  - rect: [2282, 3072, 255, 264]
  - rect: [2704, 255, 204, 225]
  - rect: [2667, 665, 234, 182]
  - rect: [2755, 1059, 191, 268]
  - rect: [2679, 1460, 269, 229]
  - rect: [2676, 2340, 260, 194]
  - rect: [2653, 2657, 296, 260]
  - rect: [2650, 3147, 292, 185]
  - rect: [2650, 3452, 297, 297]
  - rect: [3082, 272, 240, 228]
  - rect: [3094, 651, 255, 292]
  - rect: [3075, 1512, 272, 204]
  - rect: [3121, 1897, 201, 207]
  - rect: [3123, 2324, 179, 224]
  - rect: [3115, 2667, 227, 262]
  - rect: [3081, 3050, 219, 286]
  - rect: [3082, 3450, 216, 300]
  - rect: [3540, 733, 189, 185]
  - rect: [3492, 1053, 245, 293]
  - rect: [3505, 1530, 153, 219]
  - rect: [3467, 1863, 222, 206]
  - rect: [3503, 2276, 234, 253]
  - rect: [3486, 3084, 241, 163]
  - rect: [3477, 3467, 193, 269]
  - rect: [3958, 654, 161, 231]
  - rect: [3852, 1112, 229, 233]
  - rect: [3920, 1498, 178, 219]
  - rect: [3915, 2286, 173, 251]
  - rect: [3885, 2650, 171, 300]
  - rect: [3916, 3075, 152, 156]
  - rect: [3868, 3481, 244, 231]
  - rect: [4314, 1092, 202, 251]
  - rect: [4337, 1898, 165, 167]
  - rect: [4250, 2265, 288, 240]
  - rect: [4272, 2660, 265, 193]
  - rect: [4254, 3082, 231, 248]
  - rect: [4356, 3509, 154, 214]
  - rect: [4665, 251, 187, 208]
  - rect: [4696, 699, 179, 182]
  - rect: [4651, 1055, 287, 283]
  - rect: [4701, 1451, 236, 274]
  - rect: [4710, 1854, 225, 295]
  - rect: [4650, 2301, 297, 169]
  - rect: [4687, 2657, 221, 282]
  - rect: [4650, 3057, 284, 289]
  - rect: [4768, 3512, 172, 167]
  - rect: [5075, 284, 253, 245]
  - rect: [5102, 673, 243, 271]
  - rect: [5114, 1457, 227, 254]
  - rect: [5070, 1986, 219, 159]
  - rect: [5050, 2253, 293, 292]
  - rect: [5107, 2673, 213, 159]
  - rect: [5091, 3087, 217, 233]
  - rect: [5130, 3500, 200, 214]
  - rect: [5454, 651, 294, 276]
  - rect: [5452, 1091, 296, 234]
  - rect: [5511, 1536, 227, 210]
  - rect: [5468, 1854, 179, 238]
  - rect: [5469, 2266, 280, 181]
  - rect: [5503, 3055, 192, 205]
  - rect: [5502, 3459, 163, 157]
  - rect: [5914, 313, 223, 191]
  - rect: [5903, 1139, 171, 192]
  - rect: [5867, 1556, 277, 169]
  - rect: [5903, 2261, 174, 244]
  - rect: [5895, 2690, 176, 224]
  - rect: [5923, 3064, 220, 231]
  - rect: [5863, 3550, 287, 191]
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
  start: [212, 691]
- name: rover1
  type: rover
  start: [232, 691]
- name: scout1
  type: scout
  start: [252, 691]
- name: rover2
  type: rover
  start: [272, 691]
- name: rover3
  type: rover
  start: [212, 711]
- name: loader2
  type: loader
  start: [232, 711]
- name: rover4
  type: rover
  start: [252, 711]
- name: rover5
  type: rover
  start: [272, 711]
- name: rover6
  type: rover
  start: [212, 731]
- name: rover7
  type: rover
  start: [232, 731]
- name: loader3
  type: loader
  start: [252, 731]
- name: scout2
  type: scout
  start: [272, 731]
- name: loader4
  type: loader
  start: [212, 751]
- name: scout3
  type: scout
  start: [232, 751]
- name: scout4
  type: scout
  start: [252, 751]
- name: scout5
  type: scout
  start: [272, 751]
- name: rover8
  type: rover
  start: [212, 771]
- name: loader5
  type: loader
  start: [232, 771]
- name: rover9
  type: rover
  start: [252, 771]
- name: rover10
  type: rover
  start: [272, 771]
tasks:
- name: L1-1
  kind: scan
  origin: [6184, 1655]
  duration: 180
  requires: {sensor: 1}
- name: L1-2
  kind: fix
  origin: [1335, 685]
  duration: 180
  requires: {arm: 1}
- name: L1-3
  kind: lift
  origin: [443, 1855]
  duration: 240
  requires: {capacity: 2800, forklift: 1}
- name: L1-4
  kind: haul
  origin: [347, 2989]
  destination: [295, 3523]
  duration: 100
  requires: {capacity: 1400}
- name: L1-5
  kind: lift
  origin: [195, 4229]
  duration: 330
  requires: {capacity: 1900, forklift: 1}
- name: L1-6
  kind: fix
  origin: [1912, 2656]
  duration: 240
  requires: {arm: 1}
- name: L1-7
  kind: scan
  origin: [665, 710]
  duration: 120
  requires: {sensor: 1}
- name: L1-8
  kind: haul
  origin: [3767, 1668]
  destination: [4275, 1555]
  duration: 100
  requires: {capacity: 800}
- name: L1-9
  kind: fix
  origin: [584, 3517]
  duration: 190
  requires: {arm: 1}
- name: L1-10
  kind: haul
  origin: [1783, 3040]
  destination: [1527, 3290]
  duration: 120
  requires: {capacity: 1400}
- name: L2-1
  kind: scan
  origin: [4196, 4275]
  duration: 90
  requires: {sensor: 1}
- name: L2-2
  kind: fix
  origin: [1200, 1741]
  duration: 220
  requires: {arm: 1}
- name: L2-3
  kind: haul
  origin: [609, 3526]
  destination: [266, 3516]
  duration: 110
  requires: {capacity: 1000}
- name: L2-4
  kind: scan
  origin: [2861, 1939]
  duration: 110
  requires: {sensor: 1}
- name: L2-5
  kind: fix
  origin: [3233, 2224]
  duration: 250
  requires: {arm: 1}
- name: L2-6
  kind: fix
  origin: [1037, 700]
  duration: 170
  requires: {arm: 1}
- name: L2-7
  kind: scan
  origin: [1811, 3457]
  duration: 60
  requires: {sensor: 1}
- name: L2-8
  kind: fix
  origin: [1292, 696]
  duration: 130
  requires: {arm: 1}
- name: L2-9
  kind: scan
  origin: [3505, 582]
  duration: 90
  requires: {sensor: 1}
- name: L2-10
  kind: lift
  origin: [5552, 3434]
  duration: 240
  requires: {capacity: 1200, forklift: 1}
- name: L3-1
  kind: haul
  origin: [2352, 1826]
  destination: [2417, 2061]
  duration: 60
  requires: {capacity: 1400}
- name: L3-2
  kind: haul
  origin: [4675, 3908]
  destination: [4392, 4245]
  duration: 100
  requires: {capacity: 1300}
- name: L3-3
  kind: haul
  origin: [1770, 2075]
  destination: [2236, 2229]
  duration: 120
  requires: {capacity: 1000}
- name: L3-4
  kind: fix
  origin: [2968, 4172]
  duration: 190
  requires: {arm: 1}
- name: L3-5
  kind: lift
  origin: [5066, 1292]
  duration: 200
  requires: {capacity: 2100, forklift: 1}
- name: L3-6
  kind: lift
  origin: [3457, 1799]
  duration: 380
  requires: {capacity: 1200, forklift: 1}
- name: L3-7
  kind: haul
  origin: [6029, 4263]
  destination: [5572, 4298]
  duration: 100
  requires: {capacity: 1400}
- name: L3-8
  kind: fix
  origin: [1102, 1346]
  duration: 130
  requires: {arm: 1}
- name: L3-9
  kind: scan
  origin: [2412, 3726]
  duration: 100
  requires: {sensor: 1}
- name: L3-10
  kind: scan
  origin: [6207, 3835]
  duration: 140
  requires: {sensor: 1}
- name: L4-1
  kind: fix
  origin: [3065, 749]
  duration: 140
  requires: {arm: 1}
- name: L4-2
  kind: fix
  origin: [868, 2588]
  duration: 160
  requires: {arm: 1}
- name: L4-3
  kind: lift
  origin: [2146, 131]
  duration: 350
  requires: {capacity: 2200, forklift: 1}
- name: L4-4
  kind: lift
  origin: [6127, 2535]
  duration: 400
  requires: {capacity: 1600, forklift: 1}
- name: L4-5
  kind: scan
  origin: [4640, 3469]
  duration: 150
  requires: {sensor: 1}
- name: L4-6
  kind: haul
  origin: [626, 4268]
  destination: [1116, 4038]
  duration: 70
  requires: {capacity: 1000}
- name: L4-7
  kind: lift
  origin: [2203, 771]
  duration: 250
  requires: {capacity: 1100, forklift: 1}
- name: L4-8
  kind: lift
  origin: [4474, 2243]
  duration: 310
  requires: {capacity: 1900, forklift: 1}
- name: L4-9
  kind: fix
  origin: [2826, 2558]
  duration: 280
  requires: {arm: 1}
- name: L4-10
  kind: haul
  origin: [968, 2097]
  destination: [1073, 2148]
  duration: 90
  requires: {capacity: 900}
precedence:
- [L1-2, L2-1]
- [L1-4, L2-1]
- [L1-9, L2-1]
- [L1-2, L2-2]
- [L1-7, L2-2]
- [L1-8, L2-2]
- [L1-1, L2-3]
- [L1-4, L2-3]
- [L1-6, L2-3]
- [L1-4, L2-4]
- [L1-6, L2-5]
- [L1-10, L2-5]
- [L1-5, L2-6]
- [L1-8, L2-7]
- [L1-9, L2-7]
- [L1-2, L2-8]
- [L1-9, L2-8]
- [L1-5, L2-9]
- [L1-6, L2-9]
- [L1-2, L2-10]
- [L1-3, L2-10]
- [L1-4, L2-10]
- [L2-6, L3-1]
- [L2-1, L3-2]
- [L2-7, L3-2]
- [L2-10, L3-2]
- [L2-1, L3-3]
- [L2-4, L3-3]
- [L2-6, L3-3]
- [L2-1, L3-4]
- [L1-7, L3-4]
- [L2-9, L3-5]
- [L2-8, L3-6]
- [L2-10, L3-6]
- [L2-1, L3-7]
- [L2-9, L3-7]
- [L2-3, L3-8]
- [L2-7, L3-8]
- [L2-8, L3-8]
- [L1-4, L3-8]
- [L2-3, L3-9]
- [L2-9, L3-9]
- [L2-2, L3-10]
- [L2-5, L3-10]
- [L3-6, L4-1]
- [L3-7, L4-2]
- [L3-8, L4-2]
- [L3-7, L4-3]
- [L3-7, L4-4]
- [L3-9, L4-4]
- [L3-10, L4-4]
- [L3-3, L4-5]
- [L3-8, L4-5]
- [L2-4, L4-5]
- [L3-3, L4-6]
- [L3-8, L4-6]
- [L3-9, L4-6]
- [L1-8, L4-6]
- [L3-1, L4-7]
- [L3-10, L4-7]
- [L3-5, L4-8]
- [L3-6, L4-8]
- [L1-2, L4-8]
- [L3-4, L4-9]
- [L3-5, L4-9]
- [L3-10, L4-9]
- [L3-9, L4-10]
