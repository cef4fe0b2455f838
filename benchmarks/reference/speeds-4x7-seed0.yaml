format: 1
name: speeds-4x7-seed0
traits: [capacity, arm, sensor]
map:
  bounds: [0, 0, 4050, 2700]
  obstacles:
  - rect: [338, 315, 287, 241]
  - rect: [412, 842, 223, 345]
  - rect: [313, 1338, 375, 329]
  - rect: [874, 810, 265, 353]
  - rect: [812, 1446, 351, 223]
  - rect: [894, 1866, 205, 247]
  - rect: [1311, 422, 191, 213]
  - rect: [1418, 838, 239, 307]
  - rect: [1818, 356, 371, 314]
  - rect: [1823, 929, 357, 215]
  - rect: [1860, 1374, 261, 249]
  - rect: [2326, 836, 318, 299]
  - rect: [2382, 1359, 286, 254]
  - rect: [2812, 316, 326, 309]
  - rect: [2913, 1437, 250, 235]
  - rect: [2846, 1829, 318, 254]
  - rect: [3324, 318, 360, 342]
  - rect: [3392, 832, 298, 267]
  - rect: [3374, 1334, 309, 300]
  - rect: [3325, 1954, 360, 228]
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
  start: [2574, 297]
- name: van1
  type: van
  start: [2594, 297]
- name: drone1
  type: drone
  start: [2614, 297]
- name: truck1
  type: truck
  start: [2634, 297]
tasks:
- name: R1
  kind: rig
  origin: [3086, 2490]
  duration: 280
  requires: {arm: 1, capacity: 600}
- name: I2
  kind: inspect
  origin: [802, 1350]
  duration: 60
  requires: {sensor: 1}
- name: R3
  kind: rig
  origin: [1724, 949]
  duration: 420
  requires: {arm: 1, capacity: 800}
- name: R4
  kind: rig
  origin: [3829, 2244]
  duration: 360
  requires: {arm: 1, capacity: 600}
- name: R5
  kind: rig
  origin: [3174, 223]
  duration: 280
  requires: {arm: 1, capacity: 500}
- name: I6
  kind: inspect
  origin: [2967, 2483]
  duration: 230
  requires: {sensor: 1}
- name: H7
  kind: haul
  origin: [547, 1961]
  destination: [2958, 2491]
  duration: 140
  requires: {capacity: 3500}
