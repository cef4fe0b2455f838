format: 1
name: speeds-10x20-seed2
traits: [capacity, arm, sensor]
map:
  bounds: [0, 0, 6000, 4000]
  obstacles:
  - rect: [380, 419, 210, 247]
  - rect: [414, 866, 253, 304]
  - rect: [322, 1359, 358, 200]
  - rect: [344, 1822, 248, 297]
  - rect: [368, 2337, 319, 317]
  - rect: [321, 2814, 368, 374]
  - rect: [371, 3363, 197, 225]
  - rect: [861, 326, 322, 360]
  - rect: [814, 817, 363, 366]
  - rect: [837, 1327, 323, 210]
  - rect: [865, 1825, 275, 358]
  - rect: [872, 2868, 276, 267]
  - rect: [831, 3321, 280, 354]
  - rect: [1388, 826, 204, 348]
  - rect: [1364, 1376, 310, 254]
  - rect: [1381, 1816, 239, 209]
  - rect: [1331, 2403, 300, 277]
  - rect: [1356, 3313, 322, 375]
  - rect: [1824, 332, 340, 267]
  - rect: [1886, 904, 284, 224]
  - rect: [1958, 1466, 208, 193]
  - rect: [1884, 1861, 243, 276]
  - rect: [1842, 2399, 309, 286]
  - rect: [1969, 2860, 200, 299]
  - rect: [1857, 3311, 294, 374]
  - rect: [2310, 313, 378, 296]
  - rect: [2335, 820, 282, 367]
  - rect: [2398, 1311, 196, 246]
  - rect: [2327, 2487, 347, 200]
  - rect: [2344, 2816, 238, 250]
  - rect: [2310, 3405, 380, 259]
  - rect: [2823, 334, 289, 355]
  - rect: [2855, 821, 230, 337]
  - rect: [2877, 1339, 307, 318]
  - rect: [2811, 1869, 373, 320]
  - rect: [2815, 2360, 297, 321]
  - rect: [2914, 2976, 225, 211]
  - rect: [3311, 420, 362, 237]
  - rect: [3310, 810, 376, 373]
  - rect: [3365, 1404, 238, 197]
  - rect: [3393, 2846, 275, 303]
  - rect: [3920, 458, 267, 198]
  - rect: [3940, 1415, 198, 212]
  - rect: [3854, 1853, 226, 296]
  - rect: [3965, 2464, 210, 194]
  - rect: [3826, 2830, 318, 272]
  - rect: [4409, 334, 278, 212]
  - rect: [4317, 875, 370, 272]
  - rect: [4320, 1361, 258, 310]
  - rect: [4373, 1844, 279, 292]
  - rect: [4319, 2832, 322, 357]
  - rect: [4422, 3468, 264, 194]
  - rect: [4864, 402, 325, 262]
  - rect: [4869, 846, 241, 301]
  - rect: [4938, 1310, 246, 202]
  - rect: [4919, 1812, 219, 347]
  - rect: [4895, 2897, 284, 273]
  - rect: [4821, 3442, 211, 223]
  - rect: [5336, 852, 348, 319]
  - rect: [5347, 1842, 329, 241]
  - rect: [5418, 2414, 235, 219]
  - rect: [5361, 2827, 198, 293]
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
  start: [3685, 3674]
- name: van1
  type: van
  start: [1706, 941]
- name: drone1
  type: drone
  start: [3705, 3674]
- name: truck1
  type: truck
  start: [1726, 941]
- name: van2
  type: van
  start: [3725, 3674]
- name: truck2
  type: truck
  start: [1746, 941]
- name: truck3
  type: truck
  start: [3745, 3674]
- name: van3
  type: van
  start: [1766, 941]
- name: truck4
  type: truck
  start: [3685, 3694]
- name: bike1
  type: bike
  start: [1706, 961]
tasks:
- name: H1
  kind: haul
  origin: [5824, 300]
  destination: [5110, 2525]
  duration: 150
  requires: {capacity: 3100}
- name: H2
  kind: haul
  origin: [1599, 133]
  destination: [3922, 385]
  duration: 80
  requires: {capacity: 1300}
- name: H3
  kind: haul
  origin: [3582, 3240]
  destination: [5930, 3552]
  duration: 180
  requires: {capacity: 3000}
- name: H4
  kind: haul
  origin: [5912, 3268]
  destination: [4952, 2653]
  duration: 110
  requires: {capacity: 1700}
- name: H5
  kind: haul
  origin: [1397, 768]
  destination: [1407, 2384]
  duration: 70
  requires: {capacity: 1000}
- name: H6
  kind: haul
  origin: [915, 3910]
  destination: [1691, 1813]
  duration: 90
  requires: {capacity: 2100}
- name: H7
  kind: haul
  origin: [3157, 3454]
  destination: [3953, 3587]
  duration: 180
  requires: {capacity: 1200}
- name: R8
  kind: rig
  origin: [2124, 652]
  duration: 230
  requires: {arm: 1, capacity: 500}
- name: R9
  kind: rig
  origin: [5626, 3260]
  duration: 210
  requires: {arm: 1, capacity: 1200}
- name: H10
  kind: haul
  origin: [1847, 2751]
  destination: [1995, 2751]
  duration: 90
  requires: {capacity: 2100}
- name: H11
  kind: haul
  origin: [1742, 911]
  destination: [783, 3344]
  duration: 150
  requires: {capacity: 2300}
- name: H12
  kind: haul
  origin: [353, 3839]
  destination: [1048, 2502]
  duration: 140
  requires: {capacity: 1800}
- name: H13
  kind: haul
  origin: [1312, 1745]
  destination: [1240, 1043]
  duration: 160
  requires: {capacity: 1300}
- name: H14
  kind: haul
  origin: [5071, 80]
  destination: [2742, 533]
  duration: 120
  requires: {capacity: 1700}
- name: H15
  kind: haul
  origin: [1552, 1273]
  destination: [910, 1613]
  duration: 170
  requires: {capacity: 500}
- name: I16
  kind: inspect
  origin: [1819, 3103]
  duration: 80
  requires: {sensor: 1}
- name: H17
  kind: haul
  origin: [86, 1776]
  destination: [1752, 2831]
  duration: 70
  requires: {capacity: 1500}
- name: R18
  kind: rig
  origin: [279, 295]
  duration: 420
  requires: {arm: 1, capacity: 500}
- name: I19
  kind: inspect
  origin: [3202, 436]
  duration: 140
  requires: {sensor: 1}
- name: H20
  kind: haul
  origin: [2776, 341]
  destination: [882, 1267]
  duration: 160
  requires: {capacity: 2000}
