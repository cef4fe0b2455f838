format: 1
name: sar-4x7-seed2
traits: [capacity, stretcher, arm, forklift]
map:
  bounds: [0, 0, 3375, 2250]
  obstacles:
  - rect: [380, 419, 210, 247]
  - rect: [345, 1319, 345, 329]
  - rect: [856, 847, 228, 315]
  - rect: [1368, 337, 319, 317]
  - rect: [1321, 814, 368, 374]
  - rect: [1371, 1363, 197, 225]
  - rect: [1861, 326, 322, 360]
  - rect: [1814, 817, 363, 366]
  - rect: [1837, 1327, 323, 210]
  - rect: [2365, 325, 275, 358]
  - rect: [2345, 837, 303, 313]
  - rect: [2329, 1377, 339, 303]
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
  start: [1642, 1968]
- name: firetruck1
  type: firetruck
  start: [1662, 1968]
- name: ambulance1
  type: ambulance
  start: [1682, 1968]
- name: firetruck2
  type: firetruck
  start: [1702, 1968]
tasks:
- name: D1
  kind: large_debris
  origin: [300, 1833]
  destination: [3275, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D2
  kind: small_debris
  origin: [2122, 778]
  destination: [3275, 100]
  duration: 380
  requires: {capacity: 850, arm: 1, forklift: 1}
- name: D3
  kind: small_debris
  origin: [236, 514]
  destination: [3275, 100]
  duration: 280
  requires: {capacity: 550, arm: 1, forklift: 1}
- name: C1
  kind: setup_camp
  origin: [1691, 132]
  duration: 900
  requires: {capacity: 2000, arm: 1}
- name: H1
  kind: rescue_human
  origin: [1760, 1559]
  destination: [100, 2150]
  duration: 250
  requires: {capacity: 150, stretcher: 1}
- name: H2
  kind: rescue_human
  origin: [926, 1980]
  destination: [100, 2150]
  duration: 220
  requires: {capacity: 190, stretcher: 1}
- name: B1
  kind: defuse_bomb
  origin: [2321, 2143]
  duration: 540
  requires: {arm: 1}
precedence:
- [C1, H1]
- [C1, H2]
