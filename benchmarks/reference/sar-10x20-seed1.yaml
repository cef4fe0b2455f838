format: 1
name: sar-10x20-seed1
traits: [capacity, stretcher, arm, forklift]
map:
  bounds: [0, 0, 5000, 3333]
  obstacles:
  - rect: [311, 311, 334, 371]
  - rect: [435, 865, 237, 249]
  - rect: [401, 1372, 239, 268]
  - rect: [335, 2339, 350, 292]
  - rect: [830, 370, 213, 247]
  - rect: [819, 1350, 362, 228]
  - rect: [899, 1876, 201, 243]
  - rect: [814, 2315, 333, 373]
  - rect: [1320, 332, 366, 242]
  - rect: [1342, 820, 270, 288]
  - rect: [1347, 1336, 277, 338]
  - rect: [1389, 1907, 271, 197]
  - rect: [1365, 2425, 260, 201]
  - rect: [1930, 330, 231, 303]
  - rect: [1863, 858, 301, 287]
  - rect: [1908, 1443, 200, 218]
  - rect: [1850, 1817, 335, 340]
  - rect: [1868, 2322, 258, 226]
  - rect: [2363, 333, 317, 354]
  - rect: [2378, 810, 307, 242]
  - rect: [2369, 1355, 238, 327]
  - rect: [2380, 1905, 279, 231]
  - rect: [2314, 2311, 376, 374]
  - rect: [2910, 318, 255, 360]
  - rect: [2820, 935, 360, 194]
  - rect: [2814, 1340, 371, 347]
  - rect: [2905, 1921, 241, 236]
  - rect: [2817, 2312, 356, 348]
  - rect: [3325, 370, 277, 221]
  - rect: [3447, 820, 196, 322]
  - rect: [3370, 1359, 285, 191]
  - rect: [3337, 1918, 306, 210]
  - rect: [3404, 2344, 194, 328]
  - rect: [3817, 326, 358, 355]
  - rect: [3945, 878, 241, 255]
  - rect: [3835, 1847, 204, 236]
  - rect: [4312, 342, 365, 335]
  - rect: [4395, 1383, 203, 270]
  - rect: [4377, 1876, 232, 302]
  - rect: [4333, 2364, 299, 259]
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
  start: [725, 3191]
- name: firetruck1
  type: firetruck
  start: [1723, 3016]
- name: ambulance1
  type: ambulance
  start: [745, 3191]
- name: firetruck2
  type: firetruck
  start: [1743, 3016]
- name: dumptruck2
  type: dumptruck
  start: [765, 3191]
- name: dumptruck3
  type: dumptruck
  start: [1763, 3016]
- name: firetruck3
  type: firetruck
  start: [785, 3191]
- name: firetruck4
  type: firetruck
  start: [1783, 3016]
- name: firetruck5
  type: firetruck
  start: [725, 3211]
- name: firetruck6
  type: firetruck
  start: [1723, 3036]
tasks:
- name: D1
  kind: large_debris
  origin: [4854, 2279]
  destination: [4900, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D2
  kind: large_debris
  origin: [1804, 1667]
  destination: [4900, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D3
  kind: large_debris
  origin: [2798, 299]
  destination: [4900, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D4
  kind: small_debris
  origin: [2803, 738]
  destination: [4900, 100]
  duration: 290
  requires: {capacity: 550, arm: 1, forklift: 1}
- name: D5
  kind: small_debris
  origin: [4540, 1686]
  destination: [4900, 100]
  duration: 290
  requires: {capacity: 1050, arm: 1, forklift: 1}
- name: D6
  kind: small_debris
  origin: [4749, 1003]
  destination: [4900, 100]
  duration: 410
  requires: {capacity: 1050, arm: 1, forklift: 1}
- name: D7
  kind: small_debris
  origin: [3940, 1749]
  destination: [4900, 100]
  duration: 410
  requires: {capacity: 600, arm: 1, forklift: 1}
- name: D8
  kind: small_debris
  origin: [480, 3169]
  destination: [4900, 100]
  duration: 330
  requires: {capacity: 800, arm: 1, forklift: 1}
- name: D9
  kind: small_debris
  origin: [3172, 2788]
  destination: [4900, 100]
  duration: 390
  requires: {capacity: 550, arm: 1, forklift: 1}
- name: D10
  kind: small_debris
  origin: [4798, 2421]
  destination: [4900, 100]
  duration: 370
  requires: {capacity: 600, arm: 1, forklift: 1}
- name: D11
  kind: small_debris
  origin: [4572, 1318]
  destination: [4900, 100]
  duration: 410
  requires: {capacity: 650, arm: 1, forklift: 1}
- name: C1
  kind: setup_camp
  origin: [508, 2769]
  duration: 900
  requires: {capacity: 2000, arm: 1}
- name: C2
  kind: setup_camp
  origin: [2909, 1311]
  duration: 900
  requires: {capacity: 2000, arm: 1}
- name: H1
  kind: rescue_human
  origin: [4830, 3201]
  destination: [100, 3233]
  duration: 180
  requires: {capacity: 160, stretcher: 1}
- name: H2
  kind: rescue_human
  origin: [2605, 1775]
  destination: [100, 3233]
  duration: 220
  requires: {capacity: 110, stretcher: 1}
- name: H3
  kind: rescue_human
  origin: [3461, 3092]
  destination: [100, 3233]
  duration: 300
  requires: {capacity: 120, stretcher: 1}
- name: H4
  kind: rescue_human
  origin: [4892, 2220]
  destination: [100, 3233]
  duration: 270
  requires: {capacity: 180, stretcher: 1}
- name: H5
  kind: rescue_human
  origin: [4294, 2124]
  destination: [100, 3233]
  duration: 260
  requires: {capacity: 140, stretcher: 1}
- name: B1
  kind: defuse_bomb
  origin: [2518, 117]
  duration: 300
  requires: {arm: 1}
- name: B2
  kind: defuse_bomb
  origin: [993, 1645]
  duration: 480
  requires: {arm: 1}
precedence:
- [C2, H1]
- [C1, H2]
- [C1, H3]
- [C1, H4]
- [C1, H5]
