format: 1
name: speeds-4x7-seed1
traits: [capacity, arm, sensor]
map:
  bounds: [0, 0, 4050, 2700]
  obstacles:
  - rect: [311, 311, 334, 371]
  - rect: [317, 1401, 355, 270]
  - rect: [315, 1812, 312, 294]
  - rect: [835, 339, 350, 292]
  - rect: [830, 870, 213, 247]
  - rect: [916, 1333, 263, 266]
  - rect: [821, 1823, 193, 333]
  - rect: [1436, 313, 212, 377]
  - rect: [1435, 834, 245, 293]
  - rect: [1364, 1313, 251, 375]
  - rect: [1360, 1865, 271, 309]
  - rect: [1828, 310, 337, 365]
  - rect: [1819, 816, 356, 277]
  - rect: [1819, 1327, 337, 352]
  - rect: [1883, 1825, 255, 350]
  - rect: [2310, 317, 377, 333]
  - rect: [2350, 1317, 335, 340]
  - rect: [2831, 460, 281, 205]
  - rect: [2878, 1810, 307, 242]
  - rect: [3369, 355, 238, 327]
  - rect: [3380, 905, 279, 231]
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
  start: [185, 1303]
- name: van1
  type: van
  start: [205, 1303]
- name: drone1
  type: drone
  start: [225, 1303]
- name: truck1
  type: truck
  start: [245, 1303]
tasks:
- name: I1
  kind: inspect
  origin: [3218, 1144]
  duration: 160
  requires: {sensor: 1}
- name: H2
  kind: haul
  origin: [2722, 1225]
  destination: [3726, 2552]
  duration: 160
  requires: {capacity: 1900}
- name: R3
  kind: rig
  origin: [3574, 731]
  duration: 240
  requires: {arm: 1, capacity: 900}
- name: H4
  kind: haul
  origin: [3104, 2342]
  destination: [3456, 855]
  duration: 60
  requires: {capacity: 2800}
- name: H5
  kind: haul
  origin: [3333, 404]
  destination: [1847, 100]
  duration: 140
  requires: {capacity: 2800}
- name: H6
  kind: haul
  origin: [733, 1353]
  destination: [34, 1709]
  duration: 90
  requires: {capacity: 2200}
- name: H7
  kind: haul
  origin: [1708, 987]
  destination: [2560, 2064]
  duration: 100
  requires: {capacity: 500}
