format: 1
name: rare-20x40-seed1
traits: [capacity, arm, weld, scan, lift]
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
  start: [2187, 1917]
- name: welder2
  type: welder
  start: [1480, 1906]
- name: scanner1
  type: scanner
  start: [2207, 1917]
- name: scanner2
  type: scanner
  start: [1500, 1906]
- name: crane1
  type: crane
  start: [2227, 1917]
- name: crane2
  type: crane
  start: [1520, 1906]
- name: rover1
  type: rover
  start: [2247, 1917]
- name: rover2
  type: rover
  start: [1540, 1906]
- name: rover3
  type: rover
  start: [2187, 1937]
- name: rover4
  type: rover
  start: [1480, 1926]
- name: rover5
  type: rover
  start: [2207, 1937]
- name: rover6
  type: rover
  start: [1500, 1926]
- name: hauler1
  type: hauler
  start: [2227, 1937]
- name: rover7
  type: rover
  start: [1520, 1926]
- name: rover8
  type: rover
  start: [2247, 1937]
- name: hauler2
  type: hauler
  start: [1540, 1926]
- name: rover9
  type: rover
  start: [2187, 1957]
- name: hauler3
  type: hauler
  start: [1480, 1946]
- name: hauler4
  type: hauler
  start: [2207, 1957]
- name: hauler5
  type: hauler
  start: [1500, 1946]
tasks:
- name: T1
  kind: seam
  origin: [584, 3517]
  duration: 300
  requires: {scan: 1, weld: 1}
- name: T2
  kind: bridge
  origin: [1783, 3040]
  duration: 260
  requires: {scan: 1, weld: 1, lift: 1}
- name: T3
  kind: repair
  origin: [4597, 4153]
  duration: 360
  requires: {arm: 1, capacity: 150}
- name: T4
  kind: girder
  origin: [1049, 3076]
  duration: 480
  requires: {weld: 1, lift: 1}
- name: T5
  kind: seam
  origin: [2099, 4221]
  duration: 340
  requires: {scan: 1, weld: 1}
- name: T6
  kind: carry
  origin: [3587, 4206]
  destination: [2445, 181]
  duration: 130
  requires: {capacity: 300}
- name: T7
  kind: repair
  origin: [5040, 4282]
  duration: 220
  requires: {arm: 1, capacity: 350}
- name: T8
  kind: survey_lift
  origin: [4524, 228]
  duration: 330
  requires: {scan: 1, lift: 1}
- name: T9
  kind: repair
  origin: [2861, 1939]
  duration: 220
  requires: {arm: 1, capacity: 150}
- name: T10
  kind: carry
  origin: [2010, 2155]
  destination: [3337, 3094]
  duration: 110
  requires: {capacity: 1200}
- name: T11
  kind: carry
  origin: [3466, 3451]
  destination: [1037, 4196]
  duration: 110
  requires: {capacity: 200}
- name: T12
  kind: repair
  origin: [3074, 1210]
  duration: 320
  requires: {arm: 1, capacity: 50}
- name: T13
  kind: girder
  origin: [5643, 527]
  duration: 240
  requires: {weld: 1, lift: 1}
- name: T14
  kind: girder
  origin: [178, 1709]
  duration: 440
  requires: {weld: 1, lift: 1}
- name: T15
  kind: girder
  origin: [3612, 3420]
  duration: 350
  requires: {weld: 1, lift: 1}
- name: T16
  kind: bridge
  origin: [4183, 1836]
  duration: 370
  requires: {scan: 1, weld: 1, lift: 1}
- name: T17
  kind: carry
  origin: [5552, 3434]
  destination: [1445, 494]
  duration: 170
  requires: {capacity: 800}
- name: T18
  kind: carry
  origin: [1033, 1273]
  destination: [4914, 2515]
  duration: 100
  requires: {capacity: 900}
- name: T19
  kind: girder
  origin: [6006, 3008]
  duration: 180
  requires: {weld: 1, lift: 1}
- name: T20
  kind: repair
  origin: [5868, 1254]
  duration: 210
  requires: {arm: 1, capacity: 150}
- name: T21
  kind: survey_lift
  origin: [4649, 4164]
  duration: 360
  requires: {scan: 1, lift: 1}
- name: T22
  kind: repair
  origin: [4605, 2532]
  duration: 300
  requires: {arm: 1, capacity: 150}
- name: T23
  kind: survey_lift
  origin: [1770, 2075]
  duration: 370
  requires: {scan: 1, lift: 1}
- name: T24
  kind: repair
  origin: [4594, 3837]
  duration: 220
  requires: {arm: 1, capacity: 400}
- name: T25
  kind: seam
  origin: [4452, 436]
  duration: 410
  requires: {scan: 1, weld: 1}
- name: T26
  kind: carry
  origin: [2968, 1558]
  destination: [5784, 1057]
  duration: 90
  requires: {capacity: 600}
- name: T27
  kind: survey_lift
  origin: [144, 2462]
  duration: 260
  requires: {scan: 1, lift: 1}
- name: T28
  kind: carry
  origin: [1935, 102]
  destination: [4402, 1577]
  duration: 110
  requires: {capacity: 1700}
- name: T29
  kind: bridge
  origin: [5338, 3362]
  duration: 390
  requires: {scan: 1, weld: 1, lift: 1}
- name: T30
  kind: repair
  origin: [5666, 4263]
  duration: 150
  requires: {arm: 1, capacity: 400}
- name: T31
  kind: carry
  origin: [2743, 3876]
  destination: [181, 1305]
  duration: 150
  requires: {capacity: 700}
- name: T32
  kind: girder
  origin: [559, 3976]
  duration: 270
  requires: {weld: 1, lift: 1}
- name: T33
  kind: seam
  origin: [4517, 3225]
  duration: 370
  requires: {scan: 1, weld: 1}
- name: T34
  kind: carry
  origin: [580, 1572]
  destination: [4654, 2064]
  duration: 100
  requires: {capacity: 1600}
- name: T35
  kind: repair
  origin: [3500, 4133]
  duration: 340
  requires: {arm: 1, capacity: 250}
- name: T36
  kind: repair
  origin: [3152, 1830]
  duration: 230
  requires: {arm: 1, capacity: 100}
- name: T37
  kind: seam
  origin: [2760, 524]
  duration: 340
  requires: {scan: 1, weld: 1}
- name: T38
  kind: carry
  origin: [868, 2588]
  destination: [1488, 1795]
  duration: 170
  requires: {capacity: 1300}
- name: T39
  kind: repair
  origin: [377, 1432]
  duration: 120
  requires: {arm: 1, capacity: 300}
- name: T40
  kind: carry
  origin: [450, 578]
  destination: [4403, 4080]
  duration: 100
  requires: {capacity: 1800}
