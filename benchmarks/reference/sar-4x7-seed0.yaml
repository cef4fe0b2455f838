format: 1
name: sar-4x7-seed0
traits: [capacity, stretcher, arm, forklift]
map:
  bounds: [0, 0, 3375, 2250]
  obstacles:
  - rect: [338, 315, 287, 241]
  - rect: [343, 1320, 314, 364]
  - rect: [849, 392, 310, 293]
  - rect: [834, 973, 318, 190]
  - rect: [1312, 446, 351, 223]
  - rect: [1394, 866, 205, 247]
  - rect: [1833, 851, 290, 313]
  - rect: [1892, 1310, 278, 380]
  - rect: [2312, 318, 377, 371]
  - rect: [2318, 823, 321, 357]
  - rect: [2326, 1360, 327, 261]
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
  start: [1641, 206]
- name: firetruck1
  type: firetruck
  start: [1661, 206]
- name: ambulance1
  type: ambulance
  start: [1681, 206]
- name: ambulance2
  type: ambulance
  start: [1701, 206]
tasks:
- name: D1
  kind: large_debris
  origin: [3108, 1192]
  destination: [3275, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D2
  kind: small_debris
  origin: [1221, 1496]
  destination: [3275, 100]
  duration: 340
  requires: {capacity: 650, arm: 1, forklift: 1}
- name: D3
  kind: small_debris
  origin: [1104, 1596]
  destination: [3275, 100]
  duration: 350
  requires: {capacity: 850, arm: 1, forklift: 1}
- name: C1
  kind: setup_camp
  origin: [1156, 1685]
  duration: 900
  requires: {capacity: 2000, arm: 1}
- name: H1
  kind: rescue_human
  origin: [1332, 755]
  destination: [100, 2150]
  duration: 290
  requires: {capacity: 120, stretcher: 1}
- name: H2
  kind: rescue_human
  origin: [793, 1585]
  destination: [100, 2150]
  duration: 260
  requires: {capacity: 100, stretcher: 1}
- name: B1
  kind: defuse_bomb
  origin: [325, 860]
  duration: 550
  requires: {arm: 1}
precedence:
- [C1, H1]
- [C1, H2]
