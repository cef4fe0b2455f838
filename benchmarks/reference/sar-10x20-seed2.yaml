format: 1
name: sar-10x20-seed2
traits: [capacity, stretcher, arm, forklift]
map:
  bounds: [0, 0, 5000, 3333]
  obstacles:
  - rect: [380, 419, 210, 247]
  - rect: [345, 1319, 345, 329]
  - rect: [356, 2347, 228, 315]
  - rect: [868, 837, 319, 317]
  - rect: [821, 1314, 368, 374]
  - rect: [871, 1863, 197, 225]
  - rect: [861, 2326, 322, 360]
  - rect: [1314, 317, 363, 366]
  - rect: [1337, 827, 323, 210]
  - rect: [1365, 1325, 275, 358]
  - rect: [1345, 1837, 303, 313]
  - rect: [1329, 2377, 339, 303]
  - rect: [1853, 322, 282, 360]
  - rect: [1820, 876, 274, 285]
  - rect: [1812, 1329, 336, 289]
  - rect: [2331, 403, 300, 277]
  - rect: [2384, 924, 274, 263]
  - rect: [2444, 1328, 210, 336]
  - rect: [2825, 813, 220, 211]
  - rect: [2843, 1387, 262, 208]
  - rect: [2855, 1846, 308, 308]
  - rect: [2811, 2337, 346, 333]
  - rect: [3395, 401, 226, 286]
  - rect: [3478, 843, 210, 321]
  - rect: [3335, 1820, 282, 367]
  - rect: [3871, 467, 281, 191]
  - rect: [3841, 1843, 258, 275]
  - rect: [4310, 405, 380, 259]
  - rect: [4350, 1844, 289, 336]
  - rect: [4348, 2438, 247, 190]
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
  start: [4507, 330]
- name: firetruck1
  type: firetruck
  start: [2287, 407]
- name: ambulance1
  type: ambulance
  start: [4527, 330]
- name: ambulance2
  type: ambulance
  start: [2307, 407]
- name: dumptruck2
  type: dumptruck
  start: [4547, 330]
- name: dumptruck3
  type: dumptruck
  start: [2327, 407]
- name: firetruck2
  type: firetruck
  start: [4567, 330]
- name: ambulance3
  type: ambulance
  start: [3326, 3219]
- name: dumptruck4
  type: dumptruck
  start: [4507, 350]
- name: dumptruck5
  type: dumptruck
  start: [2287, 427]
tasks:
- name: D1
  kind: large_debris
  origin: [4476, 3047]
  destination: [4900, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D2
  kind: large_debris
  origin: [4298, 839]
  destination: [4900, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D3
  kind: large_debris
  origin: [3939, 859]
  destination: [4900, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D4
  kind: small_debris
  origin: [308, 2539]
  destination: [4900, 100]
  duration: 420
  requires: {capacity: 1100, arm: 1, forklift: 1}
- name: D5
  kind: small_debris
  origin: [3061, 3149]
  destination: [4900, 100]
  duration: 250
  requires: {capacity: 550, arm: 1, forklift: 1}
- name: D6
  kind: small_debris
  origin: [1299, 278]
  destination: [4900, 100]
  duration: 350
  requires: {capacity: 500, arm: 1, forklift: 1}
- name: D7
  kind: small_debris
  origin: [1939, 1704]
  destination: [4900, 100]
  duration: 320
  requires: {capacity: 900, arm: 1, forklift: 1}
- name: D8
  kind: small_debris
  origin: [3992, 2918]
  destination: [4900, 100]
  duration: 390
  requires: {capacity: 1050, arm: 1, forklift: 1}
- name: D9
  kind: small_debris
  origin: [2729, 1966]
  destination: [4900, 100]
  duration: 390
  requires: {capacity: 850, arm: 1, forklift: 1}
- name: D10
  kind: small_debris
  origin: [2039, 2728]
  destination: [4900, 100]
  duration: 420
  requires: {capacity: 750, arm: 1, forklift: 1}
- name: D11
  kind: small_debris
  origin: [3015, 195]
  destination: [4900, 100]
  duration: 420
  requires: {capacity: 1100, arm: 1, forklift: 1}
- name: C1
  kind: setup_camp
  origin: [265, 1274]
  duration: 900
  requires: {capacity: 2000, arm: 1}
- name: C2
  kind: setup_camp
  origin: [2790, 428]
  duration: 900
  requires: {capacity: 2000, arm: 1}
- name: H1
  kind: rescue_human
  origin: [2738, 1855]
  destination: [100, 3233]
  duration: 210
  requires: {capacity: 150, stretcher: 1}
- name: H2
  kind: rescue_human
  origin: [2914, 60]
  destination: [100, 3233]
  duration: 180
  requires: {capacity: 190, stretcher: 1}
- name: H3
  kind: rescue_human
  origin: [3337, 1591]
  destination: [100, 3233]
  duration: 200
  requires: {capacity: 140, stretcher: 1}
- name: H4
  kind: rescue_human
  origin: [2627, 2695]
  destination: [100, 3233]
  duration: 240
  requires: {capacity: 110, stretcher: 1}
- name: H5
  kind: rescue_human
  origin: [4792, 524]
  destination: [100, 3233]
  duration: 300
  requires: {capacity: 160, stretcher: 1}
- name: B1
  kind: defuse_bomb
  origin: [2161, 2121]
  duration: 480
  requires: {arm: 1}
- name: B2
  kind: defuse_bomb
  origin: [1814, 1307]
  duration: 510
  requires: {arm: 1}
precedence:
- [C1, H1]
- [C2, H2]
- [C1, H3]
- [C1, H4]
- [C1, H5]
