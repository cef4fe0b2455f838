format: 1
name: speeds-4x7-seed2
traits: [capacity, arm, sensor]
map:
  bounds: [0, 0, 4050, 2700]
  obstacles:
  - rect: [380, 419, 210, 247]
  - rect: [414, 866, 253, 304]
  - rect: [322, 1359, 358, 200]
  - rect: [344, 1822, 248, 297]
  - rect: [868, 337, 319, 317]
  - rect: [821, 814, 368, 374]
  - rect: [871, 1363, 197, 225]
  - rect: [861, 1826, 322, 360]
  - rect: [1314, 317, 363, 366]
  - rect: [1337, 827, 323, 210]
  - rect: [1365, 1325, 275, 358]
  - rect: [1872, 368, 276, 267]
  - rect: [1831, 821, 280, 354]
  - rect: [1888, 1826, 204, 348]
  - rect: [2364, 376, 310, 254]
  - rect: [2381, 816, 239, 209]
  - rect: [2331, 1403, 300, 277]
  - rect: [2856, 313, 322, 375]
  - rect: [2824, 832, 340, 267]
  - rect: [2886, 1404, 284, 224]
  - rect: [2958, 1966, 208, 193]
  - rect: [3384, 361, 243, 276]
  - rect: [3342, 899, 309, 286]
  - rect: [3469, 1360, 200, 299]
  - rect: [3357, 1811, 294, 374]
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
  start: [3972, 1497]
- name: van1
  type: van
  start: [3992, 1497]
- name: drone1
  type: drone
  start: [4012, 1497]
- name: bike1
  type: bike
  start: [4032, 1497]
tasks:
- name: H1
  kind: haul
  origin: [3157, 806]
  destination: [2286, 2490]
  duration: 90
  requires: {capacity: 2900}
- name: H2
  kind: haul
  origin: [152, 807]
  destination: [1284, 42]
  duration: 130
  requires: {capacity: 3000}
- name: H3
  kind: haul
  origin: [3326, 169]
  destination: [2462, 2621]
  duration: 100
  requires: {capacity: 1800}
- name: H4
  kind: haul
  origin: [978, 146]
  destination: [2576, 1041]
  duration: 180
  requires: {capacity: 1600}
- name: R5
  kind: rig
  origin: [2532, 34]
  duration: 390
  requires: {arm: 1, capacity: 300}
- name: H6
  kind: haul
  origin: [3094, 1191]
  destination: [3249, 822]
  duration: 90
  requires: {capacity: 2400}
- name: H7
  kind: haul
  origin: [2727, 2443]
  destination: [2000, 2583]
  duration: 90
  requires: {capacity: 600}
