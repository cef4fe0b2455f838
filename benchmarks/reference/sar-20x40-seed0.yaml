format: 1
name: sar-20x40-seed0
traits: [capacity, stretcher, arm, forklift]
map:
  bounds: [0, 0, 7500, 5000]
  obstacles:
  - rect: [338, 315, 287, 241]
  - rect: [343, 1320, 314, 364]
  - rect: [349, 1892, 310, 293]
  - rect: [334, 2473, 318, 190]
  - rect: [312, 3446, 351, 223]
  - rect: [394, 3866, 205, 247]
  - rect: [833, 851, 290, 313]
  - rect: [892, 1310, 278, 380]
  - rect: [812, 1818, 377, 371]
  - rect: [818, 2323, 321, 357]
  - rect: [826, 2860, 327, 261]
  - rect: [902, 3404, 282, 203]
  - rect: [849, 3912, 258, 238]
  - rect: [840, 4325, 303, 335]
  - rect: [1323, 312, 360, 326]
  - rect: [1447, 846, 206, 266]
  - rect: [1318, 1428, 235, 205]
  - rect: [1411, 2324, 254, 360]
  - rect: [1339, 3310, 234, 380]
  - rect: [1328, 4400, 361, 247]
  - rect: [1925, 822, 199, 259]
  - rect: [1828, 1316, 335, 367]
  - rect: [1817, 1850, 227, 285]
  - rect: [1885, 2310, 256, 380]
  - rect: [1817, 2823, 371, 349]
  - rect: [1885, 3321, 285, 233]
  - rect: [1889, 3854, 269, 333]
  - rect: [2322, 314, 368, 375]
  - rect: [2316, 1455, 374, 205]
  - rect: [2318, 2356, 372, 260]
  - rect: [2317, 2925, 347, 252]
  - rect: [2320, 3312, 343, 375]
  - rect: [2392, 3922, 292, 218]
  - rect: [2423, 4388, 197, 225]
  - rect: [2812, 322, 195, 249]
  - rect: [2853, 815, 334, 361]
  - rect: [2821, 1356, 202, 309]
  - rect: [2931, 1813, 255, 356]
  - rect: [2830, 2339, 297, 242]
  - rect: [2812, 2940, 359, 213]
  - rect: [2885, 3331, 245, 353]
  - rect: [2820, 3857, 344, 276]
  - rect: [2880, 4334, 268, 347]
  - rect: [3314, 350, 373, 205]
  - rect: [3321, 819, 303, 370]
  - rect: [3314, 1317, 267, 369]
  - rect: [3338, 1813, 347, 354]
  - rect: [3324, 2354, 191, 210]
  - rect: [3357, 2816, 314, 371]
  - rect: [3310, 3864, 370, 267]
  - rect: [3368, 4374, 262, 250]
  - rect: [3811, 496, 376, 191]
  - rect: [3933, 821, 241, 311]
  - rect: [3903, 1370, 287, 299]
  - rect: [3916, 2348, 250, 241]
  - rect: [3869, 2889, 317, 298]
  - rect: [3822, 3310, 332, 380]
  - rect: [3959, 4319, 199, 326]
  - rect: [4322, 320, 360, 363]
  - rect: [4348, 891, 332, 227]
  - rect: [4379, 1481, 248, 206]
  - rect: [4367, 1956, 275, 191]
  - rect: [4396, 2335, 291, 302]
  - rect: [4363, 3398, 300, 227]
  - rect: [4312, 3810, 358, 373]
  - rect: [4336, 4318, 296, 332]
  - rect: [4819, 439, 367, 202]
  - rect: [4810, 1321, 377, 356]
  - rect: [4963, 1851, 215, 336]
  - rect: [4872, 3844, 318, 311]
  - rect: [5323, 403, 258, 250]
  - rect: [5343, 885, 332, 286]
  - rect: [5413, 1934, 240, 227]
  - rect: [5356, 2310, 289, 378]
  - rect: [5428, 2828, 198, 342]
  - rect: [5391, 3359, 274, 305]
  - rect: [5322, 3959, 358, 202]
  - rect: [5375, 4438, 287, 252]
  - rect: [5810, 351, 212, 282]
  - rect: [5814, 933, 375, 206]
  - rect: [5815, 1322, 373, 342]
  - rect: [5832, 1863, 326, 233]
  - rect: [5874, 2319, 270, 293]
  - rect: [5878, 2952, 223, 190]
  - rect: [5869, 3426, 228, 216]
  - rect: [5818, 3813, 193, 377]
  - rect: [5896, 4313, 249, 377]
  - rect: [6358, 353, 285, 333]
  - rect: [6329, 828, 237, 354]
  - rect: [6391, 1335, 243, 336]
  - rect: [6317, 2394, 365, 204]
  - rect: [6330, 2875, 313, 270]
  - rect: [6357, 3860, 246, 320]
  - rect: [6344, 4313, 311, 301]
  - rect: [6818, 378, 312, 298]
  - rect: [6884, 845, 238, 345]
  - rect: [6822, 1372, 343, 222]
  - rect: [6835, 1873, 340, 273]
  - rect: [6959, 2836, 228, 243]
  - rect: [6862, 3350, 219, 297]
  - rect: [6812, 3931, 367, 206]
  - rect: [6889, 4416, 301, 223]
robot_types:
  dumptruck:
    speed: 4
    traits: {capacity: 5000, forklift: 1}
  firetruck:
    speed: 7
    traits: {capacity: 1500, arm: 1, forklift: 1}
  ambulance:
    speed: 8
    traits: {capacity: 2500, stretcher: 1, arm: 1}
robots:
- name: dumptruck1
  type: dumptruck
  start: [2271, 411]
- name: firetruck1
  type: firetruck
  start: [4587, 1257]
- name: ambulance1
  type: ambulance
  start: [2291, 411]
- name: firetruck2
  type: firetruck
  start: [4607, 1257]
- name: firetruck3
  type: firetruck
  start: [2311, 411]
- name: ambulance2
  type: ambulance
  start: [4627, 1257]
- name: dumptruck2
  type: dumptruck
  start: [4709, 4910]
- name: firetruck4
  type: firetruck
  start: [4647, 1257]
- name: dumptruck3
  type: dumptruck
  start: [2271, 431]
- name: dumptruck4
  type: dumptruck
  start: [4587, 1277]
- name: ambulance3
  type: ambulance
  start: [2291, 431]
- name: ambulance4
  type: ambulance
  start: [4607, 1277]
- name: firetruck5
  type: firetruck
  start: [2311, 431]
- name: dumptruck5
  type: dumptruck
  start: [4627, 1277]
- name: firetruck6
  type: firetruck
  start: [552, 794]
- name: dumptruck6
  type: dumptruck
  start: [4647, 1277]
- name: ambulance5
  type: ambulance
  start: [2271, 451]
- name: ambulance6
  type: ambulance
  start: [4587, 1297]
- name: firetruck7
  type: firetruck
  start: [2291, 451]
- name: firetruck8
  type: firetruck
  start: [4607, 1297]
tasks:
- name: D1
  kind: large_debris
  origin: [2702, 2940]
  destination: [7400, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D2
  kind: large_debris
  origin: [5196, 3461]
  destination: [7400, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D3
  kind: large_debris
  origin: [6757, 719]
  destination: [7400, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D4
  kind: large_debris
  origin: [1291, 3557]
  destination: [7400, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D5
  kind: large_debris
  origin: [2149, 1724]
  destination: [7400, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D6
  kind: large_debris
  origin: [2261, 1220]
  destination: [7400, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D7
  kind: small_debris
  origin: [6270, 4076]
  destination: [7400, 100]
  duration: 290
  requires: {capacity: 900, arm: 1, forklift: 1}
- name: D8
  kind: small_debris
  origin: [6728, 1305]
  destination: [7400, 100]
  duration: 280
  requires: {capacity: 550, arm: 1, forklift: 1}
- name: D9
  kind: small_debris
  origin: [4722, 137]
  destination: [7400, 100]
  duration: 270
  requires: {capacity: 900, arm: 1, forklift: 1}
- name: D10
  kind: small_debris
  origin: [3843, 4830]
  destination: [7400, 100]
  duration: 420
  requires: {capacity: 550, arm: 1, forklift: 1}
- name: D11
  kind: small_debris
  origin: [5623, 2265]
  destination: [7400, 100]
  duration: 320
  requires: {capacity: 750, arm: 1, forklift: 1}
- name: D12
  kind: small_debris
  origin: [6242, 1188]
  destination: [7400, 100]
  duration: 350
  requires: {capacity: 1050, arm: 1, forklift: 1}
- name: D13
  kind: small_debris
  origin: [3116, 3204]
  destination: [7400, 100]
  duration: 260
  requires: {capacity: 1000, arm: 1, forklift: 1}
- name: D14
  kind: small_debris
  origin: [2297, 455]
  destination: [7400, 100]
  duration: 290
  requires: {capacity: 750, arm: 1, forklift: 1}
- name: D15
  kind: small_debris
  origin: [4820, 2597]
  destination: [7400, 100]
  duration: 390
  requires: {capacity: 800, arm: 1, forklift: 1}
- name: D16
  kind: small_debris
  origin: [6611, 249]
  destination: [7400, 100]
  duration: 300
  requires: {capacity: 600, arm: 1, forklift: 1}
- name: D17
  kind: small_debris
  origin: [3070, 4225]
  destination: [7400, 100]
  duration: 240
  requires: {capacity: 1100, arm: 1, forklift: 1}
- name: D18
  kind: small_debris
  origin: [367, 2337]
  destination: [7400, 100]
  duration: 370
  requires: {capacity: 1100, arm: 1, forklift: 1}
- name: D19
  kind: small_debris
  origin: [1222, 3385]
  destination: [7400, 100]
  duration: 340
  requires: {capacity: 1100, arm: 1, forklift: 1}
- name: D20
  kind: small_debris
  origin: [5305, 3762]
  destination: [7400, 100]
  duration: 400
  requires: {capacity: 1000, arm: 1, forklift: 1}
- name: C1
  kind: setup_camp
  origin: [4170, 4081]
  duration: 900
  requires: {capacity: 2000, arm: 1}
- name: C2
  kind: setup_camp
  origin: [810, 927]
  duration: 900
  requires: {capacity: 2000, arm: 1}
- name: C3
  kind: setup_camp
  origin: [4099, 3716]
  duration: 900
  requires: {capacity: 2000, arm: 1}
- name: C4
  kind: setup_camp
  origin: [6416, 2136]
  duration: 900
  requires: {capacity: 2000, arm: 1}
- name: C5
  kind: setup_camp
  origin: [6853, 1040]
  duration: 900
  requires: {capacity: 2000, arm: 1}
- name: H1
  kind: rescue_human
  origin: [2587, 4645]
  destination: [100, 4900]
  duration: 300
  requires: {capacity: 110, stretcher: 1}
- name: H2
  kind: rescue_human
  origin: [86, 4630]
  destination: [100, 4900]
  duration: 220
  requires: {capacity: 150, stretcher: 1}
- name: H3
  kind: rescue_human
  origin: [6257, 1347]
  destination: [100, 4900]
  duration: 220
  requires: {capacity: 190, stretcher: 1}
- name: H4
  kind: rescue_human
  origin: [5352, 4258]
  destination: [100, 4900]
  duration: 300
  requires: {capacity: 150, stretcher: 1}
- name: H5
  kind: rescue_human
  origin: [4998, 4868]
  destination: [100, 4900]
  duration: 230
  requires: {capacity: 190, stretcher: 1}
- name: H6
  kind: rescue_human
  origin: [6624, 1716]
  destination: [100, 4900]
  duration: 260
  requires: {capacity: 110, stretcher: 1}
- name: H7
  kind: rescue_human
  origin: [759, 2638]
  destination: [100, 4900]
  duration: 300
  requires: {capacity: 120, stretcher: 1}
- name: H8
  kind: rescue_human
  origin: [1308, 1106]
  destination: [100, 4900]
  duration: 250
  requires: {capacity: 150, stretcher: 1}
- name: H9
  kind: rescue_human
  origin: [252, 3342]
  destination: [100, 4900]
  duration: 220
  requires: {capacity: 180, stretcher: 1}
- name: H10
  kind: rescue_human
  origin: [862, 1494]
  destination: [100, 4900]
  duration: 260
  requires: {capacity: 110, stretcher: 1}
- name: B1
  kind: defuse_bomb
  origin: [4352, 2318]
  duration: 480
  requires: {arm: 1}
- name: B2
  kind: defuse_bomb
  origin: [2172, 2302]
  duration: 370
  requires: {arm: 1}
- name: B3
  kind: defuse_bomb
  origin: [3781, 3456]
  duration: 540
  requires: {arm: 1}
- name: B4
  kind: defuse_bomb
  origin: [5198, 904]
  duration: 360
  requires: {arm: 1}
- name: B5
  kind: defuse_bomb
  origin: [2816, 4812]
  duration: 300
  requires: {arm: 1}
precedence:
- [C1, H1]
- [C5, H2]
- [C3, H3]
- [C3, H4]
- [C2, H5]
- [C2, H6]
- [C2, H7]
- [C3, H8]
- [C5, H9]
- [C3, H10]
