format: 1
name: sar-4x7-seed1
traits: [capacity, stretcher, arm, forklift]
map:
  bounds: [0, 0, 3375, 2250]
  obstacles:
  - rect: [311, 311, 334, 371]
  - rect: [435, 865, 237, 249]
  - rect: [401, 1372, 239, 268]
  - rect: [835, 839, 350, 292]
  - rect: [830, 1370, 213, 247]
  - rect: [1319, 850, 362, 228]
  - rect: [1399, 1376, 201, 243]
  - rect: [1814, 315, 333, 373]
  - rect: [1820, 832, 366, 242]
  - rect: [1842, 1320, 270, 288]
  - rect: [2347, 336, 277, 338]
  - rect: [2389, 907, 271, 197]
  - rect: [2365, 1425, 260, 201]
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
  start: [753, 1324]
- name: firetruck1
  type: firetruck
  start: [773, 1324]
- name: ambulance1
  type: ambulance
  start: [793, 1324]
- name: ambulance2
  type: ambulance
  start: [813, 1324]
tasks:
- name: D1
  kind: large_debris
  origin: [2684, 609]
  destination: [3275, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D2
  kind: small_debris
  origin: [1178, 1855]
  destination: [3275, 100]
  duration: 350
  requires: {capacity: 850, arm: 1, forklift: 1}
- name: D3
  kind: small_debris
  origin: [2256, 1148]
  destination: [3275, 100]
  duration: 420
  requires: {capacity: 1050, arm: 1, forklift: 1}
- name: C1
  kind: setup_camp
  origin: [227, 368]
  duration: 900
  requires: {capacity: 2000, arm: 1}
- name: H1
  kind: rescue_human
  origin: [1835, 1812]
  destination: [100, 2150]
  duration: 180
  requires: {capacity: 170, stretcher: 1}
- name: H2
  kind: rescue_human
  origin: [2537, 1742]
  destination: [100, 2150]
  duration: 290
  requires: {capacity: 120, stretcher: 1}
- name: B1
  kind: defuse_bomb
  origin: [1868, 1775]
  duration: 410
  requires: {arm: 1}
precedence:
- [C1, H1]
- [C1, H2]
