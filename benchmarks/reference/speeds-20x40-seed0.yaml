format: 1
name: speeds-20x40-seed0
traits: [capacity, arm, sensor]
map:
  bounds: [0, 0, 9000, 6000]
  obstacles:
  - rect: [338, 315, 287, 241]
  - rect: [412, 842, 223, 345]
  - rect: [313, 1338, 375, 329]
  - rect: [374, 2810, 265, 353]
  - rect: [312, 3446, 351, 223]
  - rect: [394, 3866, 205, 247]
  - rect: [311, 4422, 191, 213]
  - rect: [418, 4838, 239, 307]
  - rect: [818, 856, 371, 314]
  - rect: [823, 1429, 357, 215]
  - rect: [860, 1874, 261, 249]
  - rect: [826, 3336, 318, 299]
  - rect: [882, 3859, 286, 254]
  - rect: [812, 4816, 326, 309]
  - rect: [1413, 437, 250, 235]
  - rect: [1346, 829, 318, 254]
  - rect: [1324, 1318, 360, 342]
  - rect: [1392, 1832, 298, 267]
  - rect: [1374, 2334, 309, 300]
  - rect: [1325, 2954, 360, 228]
  - rect: [1345, 3417, 311, 210]
  - rect: [1329, 4314, 280, 372]
  - rect: [1313, 4882, 370, 308]
  - rect: [1823, 333, 349, 334]
  - rect: [1821, 827, 233, 340]
  - rect: [1854, 1362, 333, 325]
  - rect: [1971, 1858, 215, 329]
  - rect: [1823, 2836, 212, 354]
  - rect: [1844, 3815, 288, 375]
  - rect: [1925, 4927, 252, 234]
  - rect: [2382, 349, 271, 292]
  - rect: [2316, 1341, 345, 329]
  - rect: [2314, 1810, 367, 327]
  - rect: [2456, 2397, 218, 287]
  - rect: [2370, 2812, 284, 350]
  - rect: [2439, 3415, 233, 272]
  - rect: [2322, 3844, 335, 239]
  - rect: [2440, 4858, 213, 213]
  - rect: [2331, 5379, 353, 295]
  - rect: [2857, 366, 276, 245]
  - rect: [2845, 1312, 325, 373]
  - rect: [2813, 1876, 234, 303]
  - rect: [2811, 2413, 346, 267]
  - rect: [2871, 2824, 303, 347]
  - rect: [2828, 3819, 209, 259]
  - rect: [2896, 4407, 290, 242]
  - rect: [2885, 5311, 197, 355]
  - rect: [3344, 363, 272, 272]
  - rect: [3496, 1345, 191, 248]
  - rect: [3350, 2935, 311, 255]
  - rect: [3358, 3448, 202, 224]
  - rect: [3361, 4317, 290, 373]
  - rect: [3380, 4816, 310, 354]
  - rect: [3318, 5355, 210, 317]
  - rect: [3865, 415, 319, 265]
  - rect: [3851, 825, 325, 300]
  - rect: [3824, 1318, 333, 289]
  - rect: [3867, 2456, 275, 191]
  - rect: [3815, 3334, 374, 251]
  - rect: [3863, 3898, 300, 227]
  - rect: [3812, 4310, 358, 373]
  - rect: [3836, 4818, 296, 332]
  - rect: [3819, 5439, 367, 202]
  - rect: [4438, 411, 250, 265]
  - rect: [4320, 823, 304, 364]
  - rect: [4320, 1822, 303, 204]
  - rect: [4310, 2825, 378, 284]
  - rect: [4323, 3403, 258, 250]
  - rect: [4343, 3885, 332, 286]
  - rect: [4357, 4325, 200, 300]
  - rect: [4356, 5310, 289, 378]
  - rect: [4824, 1331, 349, 345]
  - rect: [4897, 1811, 282, 364]
  - rect: [4875, 2938, 287, 252]
  - rect: [4810, 3351, 212, 282]
  - rect: [4820, 4354, 346, 325]
  - rect: [4845, 4913, 322, 251]
  - rect: [4888, 5360, 268, 259]
  - rect: [5384, 379, 300, 211]
  - rect: [5342, 851, 273, 332]
  - rect: [5345, 1356, 264, 324]
  - rect: [5396, 2813, 249, 377]
  - rect: [5358, 3353, 285, 333]
  - rect: [5329, 3828, 237, 354]
  - rect: [5391, 4335, 243, 336]
  - rect: [5437, 4818, 242, 264]
  - rect: [5432, 5356, 192, 271]
  - rect: [5811, 466, 377, 213]
  - rect: [5882, 840, 257, 347]
  - rect: [5821, 1440, 283, 197]
  - rect: [5944, 1828, 212, 347]
  - rect: [5822, 3372, 343, 222]
  - rect: [5835, 3873, 340, 273]
  - rect: [5836, 4324, 250, 328]
  - rect: [5810, 4814, 380, 354]
  - rect: [5885, 5379, 297, 306]
  - rect: [6367, 398, 206, 229]
  - rect: [6367, 905, 223, 233]
  - rect: [6375, 1886, 253, 244]
  - rect: [6475, 2323, 194, 310]
  - rect: [6319, 2860, 340, 317]
  - rect: [6370, 3377, 296, 215]
  - rect: [6343, 3825, 326, 331]
  - rect: [6411, 4412, 204, 213]
  - rect: [6878, 395, 265, 258]
  - rect: [6828, 836, 322, 222]
  - rect: [6823, 1922, 326, 247]
  - rect: [6826, 2331, 346, 357]
  - rect: [6812, 2822, 238, 310]
  - rect: [6889, 3402, 300, 287]
  - rect: [6877, 3896, 210, 278]
  - rect: [6904, 4323, 234, 269]
  - rect: [6828, 4897, 328, 246]
  - rect: [6813, 5317, 289, 359]
  - rect: [7441, 810, 227, 267]
  - rect: [7325, 1438, 347, 198]
  - rect: [7338, 1871, 347, 295]
  - rect: [7352, 2374, 334, 265]
  - rect: [7335, 2892, 347, 294]
  - rect: [7379, 3319, 206, 371]
  - rect: [7310, 4463, 228, 217]
  - rect: [7417, 5369, 251, 261]
  - rect: [7961, 336, 223, 338]
  - rect: [7864, 1338, 326, 317]
  - rect: [7838, 1867, 349, 211]
  - rect: [7847, 2480, 310, 208]
  - rect: [7835, 2843, 233, 226]
  - rect: [7864, 3368, 300, 195]
  - rect: [7838, 3833, 335, 246]
  - rect: [7887, 4325, 269, 332]
  - rect: [7851, 4833, 301, 340]
  - rect: [7833, 5362, 278, 277]
  - rect: [8321, 369, 322, 223]
  - rect: [8313, 821, 375, 246]
  - rect: [8324, 1341, 350, 338]
  - rect: [8411, 1892, 239, 276]
  - rect: [8321, 2361, 351, 241]
  - rect: [8386, 2962, 299, 202]
  - rect: [8412, 3374, 264, 311]
  - rect: [8314, 3819, 360, 330]
  - rect: [8352, 4408, 311, 224]
  - rect: [8388, 4810, 226, 377]
  - rect: [8312, 5380, 345, 254]
robot_types:
  crawler:
    speed: 1.5
    traits: {capacity: 4000, arm: 1}
  truck:
    speed: 4
    traits: {capacity: 2000, arm: 1}
  van:
    speed: 8
    traits: {capacity: 700, arm: 1}
  bike:
    speed: 13
    traits: {capacity: 150, sensor: 1}
  drone:
    speed: 15
    traits: {sensor: 1}
    aerial: true
robots:
- name: crawler1
  type: crawler
  start: [2735, 1308]
- name: van1
  type: van
  start: [4910, 5917]
- name: drone1
  type: drone
  start: [2755, 1308]
- name: truck1
  type: truck
  start: [4930, 5917]
- name: crawler2
  type: crawler
  start: [2775, 1308]
- name: bike1
  type: bike
  start: [4950, 5917]
- name: drone2
  type: drone
  start: [2795, 1308]
- name: truck2
  type: truck
  start: [4970, 5917]
- name: truck3
  type: truck
  start: [2735, 1328]
- name: truck4
  type: truck
  start: [4910, 5937]
- name: truck5
  type: truck
  start: [2755, 1328]
- name: van2
  type: van
  start: [4930, 5937]
- name: van3
  type: van
  start: [2775, 1328]
- name: truck6
  type: truck
  start: [4950, 5937]
- name: van4
  type: van
  start: [2795, 1328]
- name: bike2
  type: bike
  start: [4970, 5937]
- name: van5
  type: van
  start: [2735, 1348]
- name: truck7
  type: truck
  start: [4910, 5957]
- name: van6
  type: van
  start: [2755, 1348]
- name: van7
  type: van
  start: [4930, 5957]
tasks:
- name: R1
  kind: rig
  origin: [5508, 5280]
  duration: 270
  requires: {arm: 1, capacity: 600}
- name: I2
  kind: inspect
  origin: [5090, 1089]
  duration: 140
  requires: {sensor: 1}
- name: I3
  kind: inspect
  origin: [4979, 501]
  duration: 90
  requires: {sensor: 1}
- name: I4
  kind: inspect
  origin: [7865, 564]
  duration: 100
  requires: {sensor: 1}
- name: H5
  kind: haul
  origin: [3523, 2899]
  destination: [2212, 1312]
  duration: 180
  requires: {capacity: 3500}
- name: I6
  kind: inspect
  origin: [4375, 5750]
  duration: 60
  requires: {sensor: 1}
- name: R7
  kind: rig
  origin: [5432, 5289]
  duration: 380
  requires: {arm: 1, capacity: 400}
- name: H8
  kind: haul
  origin: [5866, 2564]
  destination: [7234, 3017]
  duration: 120
  requires: {capacity: 2500}
- name: H9
  kind: haul
  origin: [1660, 2871]
  destination: [2396, 1245]
  duration: 70
  requires: {capacity: 1900}
- name: H10
  kind: haul
  origin: [139, 1442]
  destination: [2016, 1297]
  duration: 130
  requires: {capacity: 1100}
- name: I11
  kind: inspect
  origin: [4361, 1518]
  duration: 240
  requires: {sensor: 1}
- name: I12
  kind: inspect
  origin: [5205, 1565]
  duration: 200
  requires: {sensor: 1}
- name: H13
  kind: haul
  origin: [1381, 456]
  destination: [1995, 33]
  duration: 80
  requires: {capacity: 700}
- name: I14
  kind: inspect
  origin: [7011, 1288]
  duration: 120
  requires: {sensor: 1}
- name: R15
  kind: rig
  origin: [3292, 3563]
  duration: 270
  requires: {arm: 1, capacity: 900}
- name: H16
  kind: haul
  origin: [1086, 1692]
  destination: [740, 3068]
  duration: 150
  requires: {capacity: 2200}
- name: I17
  kind: inspect
  origin: [8821, 2689]
  duration: 160
  requires: {sensor: 1}
- name: H18
  kind: haul
  origin: [2091, 890]
  destination: [2993, 1829]
  duration: 90
  requires: {capacity: 1400}
- name: H19
  kind: haul
  origin: [7749, 3350]
  destination: [7764, 3719]
  duration: 130
  requires: {capacity: 2800}
- name: I20
  kind: inspect
  origin: [5652, 4545]
  duration: 90
  requires: {sensor: 1}
- name: H21
  kind: haul
  origin: [8490, 743]
  destination: [8931, 262]
  duration: 170
  requires: {capacity: 2100}
- name: H22
  kind: haul
  origin: [1195, 4833]
  destination: [914, 2415]
  duration: 110
  requires: {capacity: 1600}
- name: R23
  kind: rig
  origin: [602, 1308]
  duration: 240
  requires: {arm: 1, capacity: 500}
- name: H24
  kind: haul
  origin: [7202, 1698]
  destination: [8974, 1761]
  duration: 110
  requires: {capacity: 1600}
- name: R25
  kind: rig
  origin: [5752, 3980]
  duration: 370
  requires: {arm: 1, capacity: 900}
- name: H26
  kind: haul
  origin: [3711, 3489]
  destination: [5793, 4665]
  duration: 100
  requires: {capacity: 2900}
- name: R27
  kind: rig
  origin: [7694, 795]
  duration: 300
  requires: {arm: 1, capacity: 200}
- name: H28
  kind: haul
  origin: [7694, 2837]
  destination: [7546, 4815]
  duration: 70
  requires: {capacity: 1900}
- name: I29
  kind: inspect
  origin: [8876, 2911]
  duration: 140
  requires: {sensor: 1}
- name: H30
  kind: haul
  origin: [2399, 3725]
  destination: [46, 2967]
  duration: 150
  requires: {capacity: 3400}
- name: R31
  kind: rig
  origin: [6084, 4286]
  duration: 350
  requires: {arm: 1, capacity: 300}
- name: H32
  kind: haul
  origin: [5274, 5888]
  destination: [2806, 4470]
  duration: 80
  requires: {capacity: 3300}
- name: H33
  kind: haul
  origin: [3790, 5589]
  destination: [1884, 3464]
  duration: 110
  requires: {capacity: 2300}
- name: H34
  kind: haul
  origin: [5609, 5682]
  destination: [6652, 4789]
  duration: 90
  requires: {capacity: 2700}
- name: I35
  kind: inspect
  origin: [1305, 1468]
  duration: 180
  requires: {sensor: 1}
- name: H36
  kind: haul
  origin: [2751, 3977]
  destination: [2152, 4857]
  duration: 180
  requires: {capacity: 1000}
- name: R37
  kind: rig
  origin: [2298, 2138]
  duration: 400
  requires: {arm: 1, capacity: 1200}
- name: I38
  kind: inspect
  origin: [5680, 5615]
  duration: 100
  requires: {sensor: 1}
- name: H39
  kind: haul
  origin: [242, 5281]
  destination: [675, 3186]
  duration: 150
  requires: {capacity: 1100}
- name: R40
  kind: rig
  origin: [4735, 1784]
  duration: 230
  requires: {arm: 1, capacity: 700}
