format: 1
name: speeds-20x40-seed1
traits: [capacity, arm, sensor]
map:
  bounds: [0, 0, 9000, 6000]
  obstacles:
  - rect: [311, 311, 334, 371]
  - rect: [317, 1401, 355, 270]
  - rect: [315, 1812, 312, 294]
  - rect: [335, 2339, 350, 292]
  - rect: [330, 2870, 213, 247]
  - rect: [416, 3333, 263, 266]
  - rect: [321, 3823, 193, 333]
  - rect: [436, 4313, 212, 377]
  - rect: [435, 4834, 245, 293]
  - rect: [364, 5313, 251, 375]
  - rect: [860, 365, 271, 309]
  - rect: [828, 810, 337, 365]
  - rect: [819, 1316, 356, 277]
  - rect: [819, 1827, 337, 352]
  - rect: [883, 2325, 255, 350]
  - rect: [810, 2817, 377, 333]
  - rect: [850, 3817, 335, 340]
  - rect: [831, 4960, 281, 205]
  - rect: [1378, 810, 307, 242]
  - rect: [1369, 1355, 238, 327]
  - rect: [1380, 1905, 279, 231]
  - rect: [1373, 3398, 198, 282]
  - rect: [1383, 3811, 299, 302]
  - rect: [1409, 4323, 276, 365]
  - rect: [1405, 5421, 241, 236]
  - rect: [1817, 312, 356, 348]
  - rect: [1934, 1348, 217, 261]
  - rect: [1837, 1872, 332, 224]
  - rect: [1848, 2369, 311, 240]
  - rect: [1903, 2837, 259, 310]
  - rect: [1825, 3338, 286, 314]
  - rect: [1856, 4322, 206, 344]
  - rect: [1828, 4963, 357, 227]
  - rect: [1860, 5320, 218, 239]
  - rect: [2312, 342, 365, 335]
  - rect: [2321, 860, 214, 261]
  - rect: [2328, 1370, 299, 277]
  - rect: [2333, 2364, 299, 259]
  - rect: [2317, 2844, 217, 210]
  - rect: [2422, 3351, 223, 249]
  - rect: [2455, 3814, 216, 375]
  - rect: [2351, 4337, 323, 335]
  - rect: [2378, 5317, 258, 285]
  - rect: [2832, 330, 297, 230]
  - rect: [2943, 822, 242, 339]
  - rect: [2846, 1323, 341, 290]
  - rect: [2843, 2424, 329, 246]
  - rect: [2814, 2819, 375, 330]
  - rect: [2811, 3433, 369, 234]
  - rect: [2810, 3813, 376, 376]
  - rect: [2851, 4338, 304, 289]
  - rect: [2866, 4812, 322, 369]
  - rect: [3341, 388, 345, 258]
  - rect: [3399, 869, 255, 262]
  - rect: [3402, 1404, 226, 284]
  - rect: [3392, 1831, 288, 332]
  - rect: [3349, 2310, 277, 362]
  - rect: [3351, 2810, 273, 380]
  - rect: [3423, 3914, 240, 235]
  - rect: [3364, 4313, 310, 371]
  - rect: [3379, 4912, 195, 277]
  - rect: [3332, 5327, 281, 261]
  - rect: [3876, 343, 297, 321]
  - rect: [3855, 1353, 305, 206]
  - rect: [3844, 1832, 244, 340]
  - rect: [3946, 2816, 204, 292]
  - rect: [3813, 3388, 291, 296]
  - rect: [3899, 3870, 225, 278]
  - rect: [3892, 4856, 220, 318]
  - rect: [3855, 5310, 217, 380]
  - rect: [4394, 341, 192, 198]
  - rect: [4333, 850, 309, 292]
  - rect: [4392, 2363, 255, 318]
  - rect: [4421, 3370, 209, 212]
  - rect: [4310, 3830, 364, 304]
  - rect: [4339, 4323, 335, 245]
  - rect: [4315, 4850, 293, 314]
  - rect: [4444, 5384, 195, 272]
  - rect: [4829, 312, 237, 263]
  - rect: [4868, 872, 227, 231]
  - rect: [4812, 1317, 363, 358]
  - rect: [4874, 1812, 299, 347]
  - rect: [4886, 2316, 285, 373]
  - rect: [4810, 2874, 376, 215]
  - rect: [4857, 3320, 279, 357]
  - rect: [4810, 3818, 360, 367]
  - rect: [4959, 4389, 218, 211]
  - rect: [4842, 4853, 321, 310]
  - rect: [4876, 5339, 307, 344]
  - rect: [5390, 819, 288, 322]
  - rect: [5335, 1482, 277, 202]
  - rect: [5310, 1813, 372, 370]
  - rect: [5381, 2339, 270, 202]
  - rect: [5361, 2857, 275, 295]
  - rect: [5410, 3373, 254, 271]
  - rect: [5314, 4311, 373, 349]
  - rect: [5314, 4862, 374, 297]
  - rect: [5388, 5418, 287, 266]
  - rect: [5833, 315, 227, 301]
  - rect: [5833, 830, 355, 230]
  - rect: [5876, 1817, 244, 259]
  - rect: [5876, 2322, 207, 198]
  - rect: [5892, 2890, 282, 241]
  - rect: [5877, 3922, 216, 244]
  - rect: [5831, 4444, 351, 214]
  - rect: [5877, 5324, 220, 309]
  - rect: [6368, 360, 222, 284]
  - rect: [6403, 828, 278, 293]
  - rect: [6327, 1435, 363, 243]
  - rect: [6322, 1833, 326, 248]
  - rect: [6336, 2384, 328, 261]
  - rect: [6388, 2963, 224, 197]
  - rect: [6363, 3336, 209, 348]
  - rect: [6345, 4381, 275, 220]
  - rect: [6470, 4837, 213, 310]
  - rect: [6312, 5364, 368, 228]
  - rect: [6984, 323, 202, 271]
  - rect: [6892, 1321, 291, 349]
  - rect: [6859, 3348, 314, 281]
  - rect: [6820, 3824, 365, 237]
  - rect: [6914, 4336, 201, 312]
  - rect: [6816, 5419, 305, 247]
  - rect: [7389, 349, 268, 242]
  - rect: [7310, 1908, 379, 243]
  - rect: [7312, 2380, 378, 251]
  - rect: [7401, 2930, 215, 257]
  - rect: [7333, 3312, 318, 307]
  - rect: [7337, 3959, 345, 230]
  - rect: [7388, 4311, 268, 355]
  - rect: [7353, 4854, 284, 274]
  - rect: [7378, 5378, 244, 248]
  - rect: [7843, 372, 326, 264]
  - rect: [7966, 868, 220, 242]
  - rect: [7812, 1335, 243, 342]
  - rect: [7814, 1814, 342, 356]
  - rect: [7895, 2325, 194, 265]
  - rect: [7831, 2820, 341, 299]
  - rect: [7903, 3345, 236, 296]
  - rect: [7826, 4956, 236, 221]
  - rect: [7858, 5324, 245, 334]
  - rect: [8348, 389, 270, 295]
  - rect: [8329, 925, 345, 220]
  - rect: [8312, 1441, 362, 244]
  - rect: [8320, 1863, 367, 326]
  - rect: [8355, 2350, 304, 325]
  - rect: [8343, 3367, 281, 309]
  - rect: [8409, 5364, 247, 261]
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
  start: [8871, 824]
- name: van1
  type: van
  start: [446, 4742]
- name: drone1
  type: drone
  start: [8891, 824]
- name: drone2
  type: drone
  start: [466, 4742]
- name: van2
  type: van
  start: [8911, 824]
- name: truck1
  type: truck
  start: [486, 4742]
- name: crawler2
  type: crawler
  start: [8931, 824]
- name: truck2
  type: truck
  start: [506, 4742]
- name: bike1
  type: bike
  start: [8871, 844]
- name: crawler3
  type: crawler
  start: [446, 4762]
- name: truck3
  type: truck
  start: [8891, 844]
- name: truck4
  type: truck
  start: [466, 4762]
- name: van3
  type: van
  start: [8911, 844]
- name: truck5
  type: truck
  start: [486, 4762]
- name: drone3
  type: drone
  start: [8931, 844]
- name: truck6
  type: truck
  start: [506, 4762]
- name: van4
  type: van
  start: [8871, 864]
- name: bike2
  type: bike
  start: [446, 4782]
- name: drone4
  type: drone
  start: [8891, 864]
- name: drone5
  type: drone
  start: [466, 4782]
tasks:
- name: R1
  kind: rig
  origin: [8064, 168]
  duration: 200
  requires: {arm: 1, capacity: 300}
- name: I2
  kind: inspect
  origin: [2790, 517]
  duration: 230
  requires: {sensor: 1}
- name: H3
  kind: haul
  origin: [6707, 3714]
  destination: [5922, 4279]
  duration: 70
  requires: {capacity: 1600}
- name: H4
  kind: haul
  origin: [3338, 1030]
  destination: [4423, 1690]
  duration: 100
  requires: {capacity: 3100}
- name: R5
  kind: rig
  origin: [6237, 5729]
  duration: 400
  requires: {arm: 1, capacity: 1000}
- name: H6
  kind: haul
  origin: [4365, 2533]
  destination: [4222, 967]
  duration: 170
  requires: {capacity: 1000}
- name: H7
  kind: haul
  origin: [1254, 721]
  destination: [2016, 765]
  duration: 110
  requires: {capacity: 900}
- name: R8
  kind: rig
  origin: [5379, 1374]
  duration: 280
  requires: {arm: 1, capacity: 1100}
- name: H9
  kind: haul
  origin: [6176, 3703]
  destination: [6711, 1331]
  duration: 150
  requires: {capacity: 700}
- name: H10
  kind: haul
  origin: [8680, 3511]
  destination: [8963, 4916]
  duration: 60
  requires: {capacity: 1500}
- name: I11
  kind: inspect
  origin: [8105, 68]
  duration: 190
  requires: {sensor: 1}
- name: R12
  kind: rig
  origin: [7216, 4311]
  duration: 390
  requires: {arm: 1, capacity: 800}
- name: I13
  kind: inspect
  origin: [8741, 1364]
  duration: 190
  requires: {sensor: 1}
- name: I14
  kind: inspect
  origin: [862, 3382]
  duration: 200
  requires: {sensor: 1}
- name: H15
  kind: haul
  origin: [3860, 4925]
  destination: [2705, 3494]
  duration: 150
  requires: {capacity: 2400}
- name: H16
  kind: haul
  origin: [7196, 1294]
  destination: [6146, 679]
  duration: 90
  requires: {capacity: 700}
- name: H17
  kind: haul
  origin: [5130, 428]
  destination: [2650, 277]
  duration: 80
  requires: {capacity: 3000}
- name: R18
  kind: rig
  origin: [3173, 783]
  duration: 310
  requires: {arm: 1, capacity: 700}
- name: R19
  kind: rig
  origin: [909, 1248]
  duration: 200
  requires: {arm: 1, capacity: 600}
- name: I20
  kind: inspect
  origin: [8755, 3024]
  duration: 130
  requires: {sensor: 1}
- name: H21
  kind: haul
  origin: [8359, 4966]
  destination: [7371, 4372]
  duration: 160
  requires: {capacity: 1700}
- name: R22
  kind: rig
  origin: [3241, 3356]
  duration: 270
  requires: {arm: 1, capacity: 400}
- name: I23
  kind: inspect
  origin: [7784, 434]
  duration: 180
  requires: {sensor: 1}
- name: I24
  kind: inspect
  origin: [5802, 4385]
  duration: 170
  requires: {sensor: 1}
- name: I25
  kind: inspect
  origin: [7464, 2280]
  duration: 110
  requires: {sensor: 1}
- name: I26
  kind: inspect
  origin: [1425, 2346]
  duration: 220
  requires: {sensor: 1}
- name: H27
  kind: haul
  origin: [3037, 234]
  destination: [3984, 2348]
  duration: 80
  requires: {capacity: 800}
- name: H28
  kind: haul
  origin: [2138, 5819]
  destination: [178, 5252]
  duration: 160
  requires: {capacity: 1800}
- name: H29
  kind: haul
  origin: [8539, 1203]
  destination: [7063, 828]
  duration: 70
  requires: {capacity: 2100}
- name: H30
  kind: haul
  origin: [5843, 1671]
  destination: [6155, 2175]
  duration: 170
  requires: {capacity: 2000}
- name: I31
  kind: inspect
  origin: [7743, 2436]
  duration: 230
  requires: {sensor: 1}
- name: R32
  kind: rig
  origin: [2211, 240]
  duration: 210
  requires: {arm: 1, capacity: 300}
- name: R33
  kind: rig
  origin: [3687, 5125]
  duration: 270
  requires: {arm: 1, capacity: 600}
- name: H34
  kind: haul
  origin: [8513, 1283]
  destination: [6551, 2879]
  duration: 160
  requires: {capacity: 900}
- name: H35
  kind: haul
  origin: [5239, 1720]
  destination: [2819, 936]
  duration: 170
  requires: {capacity: 2300}
- name: R36
  kind: rig
  origin: [8770, 2671]
  duration: 180
  requires: {arm: 1, capacity: 800}
- name: I37
  kind: inspect
  origin: [6335, 1314]
  duration: 150
  requires: {sensor: 1}
- name: H38
  kind: haul
  origin: [4475, 607]
  destination: [4541, 231]
  duration: 160
  requires: {capacity: 1900}
- name: R39
  kind: rig
  origin: [8972, 5315]
  duration: 250
  requires: {arm: 1, capacity: 400}
- name: H40
  kind: haul
  origin: [5213, 4924]
  destination: [3298, 4808]
  duration: 120
  requires: {capacity: 3400}
