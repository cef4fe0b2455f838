format: 1
name: dag-20x40-seed0
traits: [capacity, forklift, arm, sensor]
map:
  bounds: [0, 0, 6500, 4333]
  obstacles:
  - rect: [272, 254, 227, 190]
  - rect: [331, 676, 176, 272]
  - rect: [253, 1072, 296, 260]
  - rect: [300, 2250, 209, 279]
  - rect: [252, 2757, 277, 176]
  - rect: [316, 3094, 162, 195]
  - rect: [251, 3539, 150, 168]
  - rect: [736, 272, 188, 242]
  - rect: [656, 1486, 293, 248]
  - rect: [660, 1944, 282, 170]
  - rect: [690, 2301, 206, 196]
  - rect: [662, 3470, 251, 236]
  - rect: [1107, 289, 226, 201]
  - rect: [1052, 1054, 257, 244]
  - rect: [1132, 1950, 197, 186]
  - rect: [1078, 2265, 251, 200]
  - rect: [1061, 2657, 285, 270]
  - rect: [1114, 3067, 236, 211]
  - rect: [1101, 3469, 244, 237]
  - rect: [1462, 363, 284, 180]
  - rect: [1478, 735, 246, 165]
  - rect: [1465, 1453, 221, 294]
  - rect: [1453, 1907, 292, 243]
  - rect: [1460, 2668, 276, 264]
  - rect: [1459, 3063, 184, 268]
  - rect: [1485, 3491, 263, 257]
  - rect: [1978, 288, 169, 260]
  - rect: [1860, 1070, 168, 280]
  - rect: [1876, 1854, 228, 296]
  - rect: [1941, 2743, 199, 185]
  - rect: [1907, 3480, 214, 231]
  - rect: [2255, 675, 272, 260]
  - rect: [2253, 1050, 290, 258]
  - rect: [2365, 1518, 172, 227]
  - rect: [2298, 1851, 224, 277]
  - rect: [2352, 2334, 184, 214]
  - rect: [2260, 2677, 264, 189]
  - rect: [2353, 3488, 168, 168]
  - rect: [2666, 305, 279, 233]
  - rect: [2687, 694, 218, 193]
  - rect: [2678, 1452, 257, 294]
  - rect: [2653, 1902, 184, 239]
  - rect: [2651, 2331, 273, 211]
  - rect: [2698, 2661, 239, 274]
  - rect: [2664, 3457, 165, 205]
  - rect: [3118, 327, 229, 191]
  - rect: [3109, 1051, 155, 280]
  - rect: [3077, 1492, 215, 214]
  - rect: [3197, 2278, 151, 196]
  - rect: [3082, 3549, 245, 201]
  - rect: [3488, 359, 159, 177]
  - rect: [3490, 1056, 229, 294]
  - rect: [3506, 1455, 244, 279]
  - rect: [3456, 1885, 165, 251]
  - rect: [3493, 2333, 252, 209]
  - rect: [3482, 2662, 257, 237]
  - rect: [3461, 3056, 263, 229]
  - rect: [3895, 366, 217, 150]
  - rect: [3854, 1069, 295, 198]
  - rect: [3892, 1520, 237, 179]
  - rect: [3851, 1850, 283, 295]
  - rect: [3871, 2256, 233, 262]
  - rect: [3857, 2753, 290, 159]
  - rect: [3950, 3130, 198, 209]
  - rect: [3858, 3460, 240, 287]
  - rect: [4258, 659, 239, 161]
  - rect: [4250, 1462, 298, 224]
  - rect: [4260, 1923, 203, 198]
  - rect: [4276, 2309, 262, 226]
  - rect: [4287, 2662, 158, 237]
  - rect: [4286, 3450, 228, 299]
  - rect: [4661, 1067, 275, 272]
  - rect: [4718, 1450, 223, 287]
  - rect: [4702, 2351, 226, 199]
  - rect: [4650, 2682, 167, 223]
  - rect: [4658, 3485, 273, 256]
  - rect: [5078, 332, 254, 198]
  - rect: [5111, 690, 212, 204]
  - rect: [5109, 1104, 237, 167]
  - rect: [5075, 1483, 215, 262]
  - rect: [5077, 1886, 209, 256]
  - rect: [5118, 3053, 196, 297]
  - rect: [5088, 3484, 225, 263]
  - rect: [5465, 264, 187, 280]
  - rect: [5514, 670, 192, 265]
  - rect: [5550, 1056, 191, 209]
  - rect: [5546, 1486, 152, 214]
  - rect: [5450, 1974, 298, 168]
  - rect: [5507, 2274, 203, 274]
  - rect: [5459, 2753, 223, 156]
  - rect: [5556, 3064, 167, 274]
  - rect: [5859, 699, 271, 175]
  - rect: [5869, 1100, 269, 216]
  - rect: [5870, 1461, 198, 259]
  - rect: [5850, 1853, 300, 280]
  - rect: [5909, 2304, 235, 242]
  - rect: [5895, 2720, 162, 181]
  - rect: [5895, 3125, 176, 184]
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
  start: [547, 667]
- name: rover1
  type: rover
  start: [567, 667]
- name: scout1
  type: scout
  start: [587, 667]
- name: loader2
  type: loader
  start: [607, 667]
- name: rover2
  type: rover
  start: [547, 687]
- name: loader3
  type: loader
  start: [567, 687]
- name: loader4
  type: loader
  start: [587, 687]
- name: scout2
  type: scout
  start: [607, 687]
- name: scout3
  type: scout
  start: [547, 707]
- name: rover3
  type: rover
  start: [567, 707]
- name: loader5
  type: loader
  start: [587, 707]
- name: rover4
  type: rover
  start: [607, 707]
- name: loader6
  type: loader
  start: [547, 727]
- name: scout4
  type: scout
  start: [567, 727]
- name: scout5
  type: scout
  start: [587, 727]
- name: rover5
  type: rover
  start: [607, 727]
- name: rover6
  type: rover
  start: [547, 747]
- name: loader7
  type: loader
  start: [567, 747]
- name: loader8
  type: loader
  start: [587, 747]
- name: rover7
  type: rover
  start: [607, 747]
tasks:
- name: L1-1
  kind: haul
  origin: [2565, 2724]
  destination: [3156, 2205]
  duration: 70
  requires: {capacity: 900}
- name: L1-2
  kind: lift
  origin: [3832, 3008]
  duration: 340
  requires: {capacity: 1300, forklift: 1}
- name: L1-3
  kind: haul
  origin: [2038, 737]
  destination: [2297, 477]
  duration: 80
  requires: {capacity: 800}
- name: L1-4
  kind: fix
  origin: [5332, 1288]
  duration: 230
  requires: {arm: 1}
- name: L1-5
  kind: lift
  origin: [1477, 328]
  duration: 230
  requires: {capacity: 2100, forklift: 1}
- name: L1-6
  kind: lift
  origin: [3332, 4212]
  duration: 350
  requires: {capacity: 1800, forklift: 1}
- name: L1-7
  kind: lift
  origin: [3029, 1713]
  duration: 320
  requires: {capacity: 2400, forklift: 1}
- name: L1-8
  kind: lift
  origin: [782, 3138]
  duration: 260
  requires: {capacity: 1600, forklift: 1}
- name: L1-9
  kind: fix
  origin: [4186, 2252]
  duration: 280
  requires: {arm: 1}
- name: L1-10
  kind: haul
  origin: [278, 1414]
  destination: [183, 976]
  duration: 70
  requires: {capacity: 1000}
- name: L2-1
  kind: fix
  origin: [5527, 50]
  duration: 270
  requires: {arm: 1}
- name: L2-2
  kind: scan
  origin: [4552, 3560]
  duration: 130
  requires: {sensor: 1}
- name: L2-3
  kind: fix
  origin: [4856, 4107]
  duration: 130
  requires: {arm: 1}
- name: L2-4
  kind: lift
  origin: [6386, 423]
  duration: 390
  requires: {capacity: 1600, forklift: 1}
- name: L2-5
  kind: scan
  origin: [3215, 760]
  duration: 160
  requires: {sensor: 1}
- name: L2-6
  kind: haul
  origin: [6377, 1957]
  destination: [6369, 1491]
  duration: 120
  requires: {capacity: 900}
- name: L2-7
  kind: haul
  origin: [3433, 4261]
  destination: [3105, 3784]
  duration: 70
  requires: {capacity: 800}
- name: L2-8
  kind: lift
  origin: [4362, 1364]
  duration: 350
  requires: {capacity: 1500, forklift: 1}
- name: L2-9
  kind: scan
  origin: [4505, 1381]
  duration: 130
  requires: {sensor: 1}
- name: L2-10
  kind: scan
  origin: [2989, 1001]
  duration: 160
  requires: {sensor: 1}
- name: L3-1
  kind: haul
  origin: [4357, 1281]
  destination: [4394, 1729]
  duration: 90
  requires: {capacity: 1300}
- name: L3-2
  kind: scan
  origin: [1026, 3378]
  duration: 160
  requires: {sensor: 1}
- name: L3-3
  kind: haul
  origin: [3821, 2439]
  destination: [4244, 2304]
  duration: 100
  requires: {capacity: 700}
- name: L3-4
  kind: haul
  origin: [1298, 829]
  destination: [1426, 986]
  duration: 70
  requires: {capacity: 1000}
- name: L3-5
  kind: lift
  origin: [3289, 3198]
  duration: 240
  requires: {capacity: 2000, forklift: 1}
- name: L3-6
  kind: fix
  origin: [452, 3069]
  duration: 270
  requires: {arm: 1}
- name: L3-7
  kind: fix
  origin: [6464, 2497]
  duration: 270
  requires: {arm: 1}
- name: L3-8
  kind: scan
  origin: [4387, 252]
  duration: 110
  requires: {sensor: 1}
- name: L3-9
  kind: fix
  origin: [3295, 1320]
  duration: 300
  requires: {arm: 1}
- name: L3-10
  kind: haul
  origin: [6392, 789]
  destination: [5848, 411]
  duration: 120
  requires: {capacity: 1000}
- name: L4-1
  kind: haul
  origin: [6010, 4195]
  destination: [5932, 4289]
  duration: 60
  requires: {capacity: 1200}
- name: L4-2
  kind: lift
  origin: [1398, 2822]
  duration: 280
  requires: {capacity: 2700, forklift: 1}
- name: L4-3
  kind: lift
  origin: [3731, 768]
  duration: 230
  requires: {capacity: 2100, forklift: 1}
- name: L4-4
  kind: fix
  origin: [3988, 2711]
  duration: 250
  requires: {arm: 1}
- name: L4-5
  kind: lift
  origin: [3759, 1132]
  duration: 320
  requires: {capacity: 1300, forklift: 1}
- name: L4-6
  kind: haul
  origin: [53, 853]
  destination: [47, 1295]
  duration: 70
  requires: {capacity: 900}
- name: L4-7
  kind: fix
  origin: [6417, 650]
  duration: 150
  requires: {arm: 1}
- name: L4-8
  kind: lift
  origin: [2913, 1230]
  duration: 260
  requires: {capacity: 1200, forklift: 1}
- name: L4-9
  kind: haul
  origin: [5019, 2719]
  destination: [5330, 2323]
  duration: 120
  requires: {capacity: 700}
- name: L4-10
  kind: fix
  origin: [5237, 1065]
  duration: 120
  requires: {arm: 1}
precedence:
- [L1-5, L2-1]
- [L1-6, L2-2]
- [L1-7, L2-2]
- [L1-9, L2-2]
- [L1-3, L2-3]
- [L1-4, L2-3]
- [L1-9, L2-3]
- [L1-9, L2-4]
- [L1-10, L2-4]
- [L1-5, L2-5]
- [L1-7, L2-5]
- [L1-9, L2-5]
- [L1-2, L2-6]
- [L1-4, L2-6]
- [L1-5, L2-7]
- [L1-6, L2-7]
- [L1-2, L2-8]
- [L1-5, L2-8]
- [L1-5, L2-9]
- [L1-6, L2-9]
- [L1-10, L2-9]
- [L1-2, L2-10]
- [L1-4, L2-10]
- [L1-9, L2-10]
- [L2-3, L3-1]
- [L2-7, L3-1]
- [L2-4, L3-2]
- [L2-8, L3-3]
- [L2-10, L3-3]
- [L1-8, L3-3]
- [L2-10, L3-4]
- [L2-1, L3-5]
- [L2-2, L3-5]
- [L2-2, L3-6]
- [L2-3, L3-6]
- [L2-6, L3-7]
- [L2-7, L3-7]
- [L2-6, L3-8]
- [L2-6, L3-9]
- [L2-7, L3-9]
- [L2-1, L3-10]
- [L2-3, L3-10]
- [L2-6, L3-10]
- [L1-5, L3-10]
- [L3-6, L4-1]
- [L3-2, L4-2]
- [L3-4, L4-2]
- [L3-8, L4-2]
- [L2-9, L4-2]
- [L3-3, L4-3]
- [L3-8, L4-3]
- [L3-10, L4-4]
- [L3-5, L4-5]
- [L3-4, L4-6]
- [L3-5, L4-6]
- [L3-6, L4-7]
- [L3-9, L4-7]
- [L3-10, L4-7]
- [L3-3, L4-8]
- [L3-5, L4-8]
- [L2-8, L4-8]
- [L3-1, L4-9]
- [L3-9, L4-9]
- [L3-10, L4-9]
- [L1-3, L4-9]
- [L3-1, L4-10]
- [L3-5, L4-10]
