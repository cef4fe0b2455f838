format: 1
name: rare-20x40-seed0
traits: [capacity, arm, weld, scan, lift]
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
  start: [2150, 3206]
- name: welder2
  type: welder
  start: [3970, 1307]
- name: scanner1
  type: scanner
  start: [2170, 3206]
- name: scanner2
  type: scanner
  start: [3990, 1307]
- name: crane1
  type: crane
  start: [2190, 3206]
- name: crane2
  type: crane
  start: [4010, 1307]
- name: rover1
  type: rover
  start: [2210, 3206]
- name: rover2
  type: rover
  start: [4030, 1307]
- name: rover3
  type: rover
  start: [2150, 3226]
- name: rover4
  type: rover
  start: [3970, 1327]
- name: rover5
  type: rover
  start: [2170, 3226]
- name: hauler1
  type: hauler
  start: [3990, 1327]
- name: hauler2
  type: hauler
  start: [2190, 3226]
- name: rover6
  type: rover
  start: [4010, 1327]
- name: rover7
  type: rover
  start: [2210, 3226]
- name: rover8
  type: rover
  start: [4030, 1327]
- name: rover9
  type: rover
  start: [2150, 3246]
- name: hauler3
  type: hauler
  start: [3970, 1347]
- name: hauler4
  type: hauler
  start: [2170, 3246]
- name: hauler5
  type: hauler
  start: [3990, 1347]
tasks:
- name: T1
  kind: carry
  origin: [782, 3138]
  destination: [1926, 1533]
  duration: 140
  requires: {capacity: 1000}
- name: T2
  kind: carry
  origin: [5405, 1851]
  destination: [2118, 850]
  duration: 100
  requires: {capacity: 1800}
- name: T3
  kind: survey_lift
  origin: [890, 715]
  duration: 180
  requires: {scan: 1, lift: 1}
- name: T4
  kind: seam
  origin: [5334, 3369]
  duration: 300
  requires: {scan: 1, weld: 1}
- name: T5
  kind: repair
  origin: [4552, 3560]
  duration: 250
  requires: {arm: 1, capacity: 350}
- name: T6
  kind: survey_lift
  origin: [4610, 3275]
  duration: 300
  requires: {scan: 1, lift: 1}
- name: T7
  kind: carry
  origin: [4856, 4107]
  destination: [576, 4103]
  duration: 110
  requires: {capacity: 1700}
- name: T8
  kind: carry
  origin: [1323, 1491]
  destination: [6083, 641]
  duration: 60
  requires: {capacity: 1700}
- name: T9
  kind: carry
  origin: [2104, 2299]
  destination: [6425, 1622]
  duration: 160
  requires: {capacity: 1000}
- name: T10
  kind: repair
  origin: [1135, 4065]
  duration: 260
  requires: {arm: 1, capacity: 250}
- name: T11
  kind: bridge
  origin: [6358, 2325]
  duration: 350
  requires: {scan: 1, weld: 1, lift: 1}
- name: T12
  kind: repair
  origin: [2935, 3616]
  duration: 140
  requires: {arm: 1, capacity: 400}
- name: T13
  kind: carry
  origin: [2215, 2732]
  destination: [636, 2288]
  duration: 180
  requires: {capacity: 500}
- name: T14
  kind: girder
  origin: [1755, 3360]
  duration: 240
  requires: {weld: 1, lift: 1}
- name: T15
  kind: survey_lift
  origin: [3749, 2182]
  duration: 340
  requires: {scan: 1, lift: 1}
- name: T16
  kind: carry
  origin: [2044, 3287]
  destination: [1922, 2704]
  duration: 80
  requires: {capacity: 900}
- name: T17
  kind: repair
  origin: [2280, 2658]
  duration: 190
  requires: {arm: 1, capacity: 250}
- name: T18
  kind: seam
  origin: [5113, 2253]
  duration: 360
  requires: {scan: 1, weld: 1}
- name: T19
  kind: survey_lift
  origin: [1498, 2185]
  duration: 390
  requires: {scan: 1, lift: 1}
- name: T20
  kind: repair
  origin: [1144, 856]
  duration: 120
  requires: {arm: 1, capacity: 300}
- name: T21
  kind: repair
  origin: [1918, 2301]
  duration: 330
  requires: {arm: 1, capacity: 200}
- name: T22
  kind: girder
  origin: [5060, 2063]
  duration: 270
  requires: {weld: 1, lift: 1}
- name: T23
  kind: survey_lift
  origin: [1026, 1969]
  duration: 400
  requires: {scan: 1, lift: 1}
- name: T24
  kind: seam
  origin: [1764, 1602]
  duration: 360
  requires: {scan: 1, weld: 1}
- name: T25
  kind: seam
  origin: [3660, 295]
  duration: 470
  requires: {scan: 1, weld: 1}
- name: T26
  kind: repair
  origin: [3713, 724]
  duration: 350
  requires: {arm: 1, capacity: 400}
- name: T27
  kind: carry
  origin: [372, 223]
  destination: [401, 3409]
  duration: 80
  requires: {capacity: 1200}
- name: T28
  kind: girder
  origin: [4094, 840]
  duration: 480
  requires: {weld: 1, lift: 1}
- name: T29
  kind: carry
  origin: [3289, 653]
  destination: [3580, 243]
  duration: 80
  requires: {capacity: 900}
- name: T30
  kind: seam
  origin: [5018, 3069]
  duration: 430
  requires: {scan: 1, weld: 1}
- name: T31
  kind: girder
  origin: [2923, 1281]
  duration: 400
  requires: {weld: 1, lift: 1}
- name: T32
  kind: repair
  origin: [2351, 4304]
  duration: 260
  requires: {arm: 1, capacity: 350}
- name: T33
  kind: repair
  origin: [2314, 2650]
  duration: 270
  requires: {arm: 1, capacity: 250}
- name: T34
  kind: repair
  origin: [3627, 252]
  duration: 210
  requires: {arm: 1, capacity: 150}
- name: T35
  kind: seam
  origin: [2217, 2197]
  duration: 270
  requires: {scan: 1, weld: 1}
- name: T36
  kind: survey_lift
  origin: [6412, 2650]
  duration: 450
  requires: {scan: 1, lift: 1}
- name: T37
  kind: repair
  origin: [6392, 789]
  duration: 220
  requires: {arm: 1, capacity: 250}
- name: T38
  kind: repair
  origin: [542, 812]
  duration: 330
  requires: {arm: 1, capacity: 50}
- name: T39
  kind: carry
  origin: [1709, 2370]
  destination: [94, 1039]
  duration: 80
  requires: {capacity: 1700}
- name: T40
  kind: bridge
  origin: [6301, 2168]
  duration: 450
  requires: {scan: 1, weld: 1, lift: 1}
