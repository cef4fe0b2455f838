format: 1
name: chains-20x40-seed1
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
- name: A1
  kind: scan
  origin: [6184, 1655]
  duration: 180
  requires: {sensor: 1}
- name: A2
  kind: fix
  origin: [5837, 2296]
  duration: 220
  requires: {arm: 1}
- name: A3
  kind: haul
  origin: [6449, 1767]
  destination: [5881, 1997]
  duration: 90
  requires: {capacity: 1400}
- name: A4
  kind: haul
  origin: [6422, 1567]
  destination: [6222, 1942]
  duration: 60
  requires: {capacity: 1500}
- name: A5
  kind: fix
  origin: [6217, 1535]
  duration: 170
  requires: {arm: 1}
- name: A6
  kind: lift
  origin: [6111, 2120]
  duration: 250
  requires: {capacity: 1300, forklift: 1}
- name: A7
  kind: fix
  origin: [5922, 1506]
  duration: 240
  requires: {arm: 1}
- name: A8
  kind: fix
  origin: [6169, 2189]
  duration: 230
  requires: {arm: 1}
- name: A9
  kind: fix
  origin: [5773, 1612]
  duration: 270
  requires: {arm: 1}
- name: A10
  kind: fix
  origin: [6238, 1817]
  duration: 150
  requires: {arm: 1}
- name: B1
  kind: fix
  origin: [4617, 2969]
  duration: 160
  requires: {arm: 1}
- name: B2
  kind: fix
  origin: [5286, 3027]
  duration: 140
  requires: {arm: 1}
- name: B3
  kind: lift
  origin: [5445, 2853]
  duration: 200
  requires: {capacity: 2500, forklift: 1}
- name: B4
  kind: scan
  origin: [5039, 3241]
  duration: 180
  requires: {sensor: 1}
- name: B5
  kind: lift
  origin: [4912, 3757]
  duration: 270
  requires: {capacity: 2200, forklift: 1}
- name: B6
  kind: fix
  origin: [4954, 3950]
  duration: 210
  requires: {arm: 1}
- name: B7
  kind: fix
  origin: [4973, 3774]
  duration: 160
  requires: {arm: 1}
- name: B8
  kind: lift
  origin: [5120, 3737]
  duration: 230
  requires: {capacity: 1500, forklift: 1}
- name: B9
  kind: fix
  origin: [5781, 3575]
  duration: 170
  requires: {arm: 1}
- name: B10
  kind: scan
  origin: [6201, 2904]
  duration: 140
  requires: {sensor: 1}
- name: C1
  kind: lift
  origin: [5190, 3758]
  duration: 230
  requires: {capacity: 1100, forklift: 1}
- name: C2
  kind: scan
  origin: [5665, 3758]
  duration: 130
  requires: {sensor: 1}
- name: C3
  kind: fix
  origin: [5968, 3367]
  duration: 220
  requires: {arm: 1}
- name: C4
  kind: haul
  origin: [6480, 3952]
  destination: [6360, 3565]
  duration: 70
  requires: {capacity: 700}
- name: C5
  kind: lift
  origin: [5858, 4227]
  duration: 260
  requires: {capacity: 2400, forklift: 1}
- name: C6
  kind: fix
  origin: [5631, 3774]
  duration: 190
  requires: {arm: 1}
- name: C7
  kind: lift
  origin: [5706, 3510]
  duration: 390
  requires: {capacity: 2500, forklift: 1}
- name: C8
  kind: haul
  origin: [5558, 4077]
  destination: [5303, 3806]
  duration: 70
  requires: {capacity: 1500}
- name: C9
  kind: haul
  origin: [5858, 4050]
  destination: [6416, 3972]
  duration: 100
  requires: {capacity: 1100}
- name: C10
  kind: fix
  origin: [6117, 4051]
  duration: 270
  requires: {arm: 1}
- name: D1
  kind: haul
  origin: [2195, 3470]
  destination: [2349, 3957]
  duration: 90
  requires: {capacity: 1500}
- name: D2
  kind: fix
  origin: [1919, 3297]
  duration: 180
  requires: {arm: 1}
- name: D3
  kind: fix
  origin: [2468, 3950]
  duration: 190
  requires: {arm: 1}
- name: D4
  kind: fix
  origin: [2129, 3271]
  duration: 230
  requires: {arm: 1}
- name: D5
  kind: lift
  origin: [2522, 2986]
  duration: 200
  requires: {capacity: 2100, forklift: 1}
- name: D6
  kind: fix
  origin: [2257, 3482]
  duration: 220
  requires: {arm: 1}
- name: D7
  kind: lift
  origin: [2137, 4018]
  duration: 220
  requires: {capacity: 2000, forklift: 1}
- name: D8
  kind: haul
  origin: [2589, 4095]
  destination: [2832, 4213]
  duration: 120
  requires: {capacity: 700}
- name: D9
  kind: scan
  origin: [1956, 4125]
  duration: 170
  requires: {sensor: 1}
- name: D10
  kind: lift
  origin: [1846, 4226]
  duration: 200
  requires: {capacity: 1500, forklift: 1}
precedence:
- [A1, A2]
- [A2, A3]
- [A3, A4]
- [A4, A5]
- [A5, A6]
- [A6, A7]
- [A7, A8]
- [A8, A9]
- [A9, A10]
- [B1, B2]
- [B2, B3]
- [B3, B4]
- [B4, B5]
- [B5, B6]
- [B6, B7]
- [B7, B8]
- [B8, B9]
- [B9, B10]
- [C1, C2]
- [C2, C3]
- [C3, C4]
- [C4, C5]
- [C5, C6]
- [C6, C7]
- [C7, C8]
- [C8, C9]
- [C9, C10]
- [D1, D2]
- [D2, D3]
- [D3, D4]
- [D4, D5]
- [D5, D6]
- [D6, D7]
- [D7, D8]
- [D8, D9]
- [D9, D10]
