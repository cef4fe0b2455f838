format: 1
name: chains-20x40-seed0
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
- name: A1
  kind: haul
  origin: [2565, 2724]
  destination: [3156, 2205]
  duration: 70
  requires: {capacity: 900}
- name: A2
  kind: lift
  origin: [2691, 2998]
  duration: 340
  requires: {capacity: 1300, forklift: 1}
- name: A3
  kind: fix
  origin: [2994, 2875]
  duration: 290
  requires: {arm: 1}
- name: A4
  kind: scan
  origin: [3471, 3326]
  duration: 170
  requires: {sensor: 1}
- name: A5
  kind: lift
  origin: [3438, 3890]
  duration: 250
  requires: {capacity: 2100, forklift: 1}
- name: A6
  kind: lift
  origin: [2763, 3390]
  duration: 320
  requires: {capacity: 1900, forklift: 1}
- name: A7
  kind: fix
  origin: [3429, 4067]
  duration: 140
  requires: {arm: 1}
- name: A8
  kind: lift
  origin: [3381, 3742]
  duration: 320
  requires: {capacity: 2400, forklift: 1}
- name: A9
  kind: scan
  origin: [3261, 3863]
  duration: 90
  requires: {sensor: 1}
- name: A10
  kind: fix
  origin: [3055, 3907]
  duration: 210
  requires: {arm: 1}
- name: B1
  kind: lift
  origin: [5752, 190]
  duration: 280
  requires: {capacity: 2700, forklift: 1}
- name: B2
  kind: haul
  origin: [5241, 158]
  destination: [4650, 626]
  duration: 110
  requires: {capacity: 900}
- name: B3
  kind: haul
  origin: [4601, 409]
  destination: [4191, 692]
  duration: 90
  requires: {capacity: 1400}
- name: B4
  kind: scan
  origin: [4896, 844]
  duration: 110
  requires: {sensor: 1}
- name: B5
  kind: lift
  origin: [5475, 924]
  duration: 370
  requires: {capacity: 2000, forklift: 1}
- name: B6
  kind: fix
  origin: [5823, 1556]
  duration: 130
  requires: {arm: 1}
- name: B7
  kind: lift
  origin: [6417, 1411]
  duration: 270
  requires: {capacity: 2700, forklift: 1}
- name: B8
  kind: lift
  origin: [6473, 843]
  duration: 390
  requires: {capacity: 1600, forklift: 1}
- name: B9
  kind: fix
  origin: [6150, 1531]
  duration: 190
  requires: {arm: 1}
- name: B10
  kind: scan
  origin: [6309, 1523]
  duration: 80
  requires: {sensor: 1}
- name: C1
  kind: scan
  origin: [5039, 4139]
  duration: 170
  requires: {sensor: 1}
- name: C2
  kind: haul
  origin: [5712, 3910]
  destination: [5802, 3764]
  duration: 110
  requires: {capacity: 800}
- name: C3
  kind: scan
  origin: [6102, 3333]
  duration: 170
  requires: {sensor: 1}
- name: C4
  kind: lift
  origin: [5505, 3373]
  duration: 250
  requires: {capacity: 2400, forklift: 1}
- name: C5
  kind: scan
  origin: [5069, 2911]
  duration: 120
  requires: {sensor: 1}
- name: C6
  kind: haul
  origin: [5119, 2249]
  destination: [5325, 2649]
  duration: 60
  requires: {capacity: 800}
- name: C7
  kind: scan
  origin: [5294, 1793]
  duration: 110
  requires: {sensor: 1}
- name: C8
  kind: scan
  origin: [5038, 1913]
  duration: 160
  requires: {sensor: 1}
- name: C9
  kind: lift
  origin: [4986, 2071]
  duration: 260
  requires: {capacity: 1900, forklift: 1}
- name: C10
  kind: lift
  origin: [5260, 2471]
  duration: 340
  requires: {capacity: 1700, forklift: 1}
- name: D1
  kind: fix
  origin: [6302, 135]
  duration: 240
  requires: {arm: 1}
- name: D2
  kind: fix
  origin: [6372, 414]
  duration: 250
  requires: {arm: 1}
- name: D3
  kind: scan
  origin: [5881, 365]
  duration: 80
  requires: {sensor: 1}
- name: D4
  kind: scan
  origin: [6200, 902]
  duration: 90
  requires: {sensor: 1}
- name: D5
  kind: haul
  origin: [6067, 1026]
  destination: [6359, 1540]
  duration: 120
  requires: {capacity: 600}
- name: D6
  kind: scan
  origin: [5420, 1358]
  duration: 80
  requires: {sensor: 1}
- name: D7
  kind: scan
  origin: [4803, 1763]
  duration: 140
  requires: {sensor: 1}
- name: D8
  kind: lift
  origin: [4208, 1842]
  duration: 310
  requires: {capacity: 1800, forklift: 1}
- name: D9
  kind: haul
  origin: [3602, 2181]
  destination: [3930, 2543]
  duration: 80
  requires: {capacity: 1000}
- name: D10
  kind: fix
  origin: [3314, 1719]
  duration: 170
  requires: {arm: 1}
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
