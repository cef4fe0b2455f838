format: 1
name: sar-10x20-seed0
traits: [capacity, stretcher, arm, forklift]
map:
  bounds: [0, 0, 5000, 3333]
  obstacles:
  - rect: [338, 315, 287, 241]
  - rect: [343, 1320, 314, 364]
  - rect: [349, 1892, 310, 293]
  - rect: [334, 2473, 318, 190]
  - rect: [812, 946, 351, 223]
  - rect: [894, 1366, 205, 247]
  - rect: [1333, 351, 290, 313]
  - rect: [1392, 810, 278, 380]
  - rect: [1312, 1318, 377, 371]
  - rect: [1318, 1823, 321, 357]
  - rect: [1326, 2360, 327, 261]
  - rect: [1902, 404, 282, 203]
  - rect: [1849, 912, 258, 238]
  - rect: [1840, 1325, 303, 335]
  - rect: [1823, 1812, 360, 326]
  - rect: [1947, 2346, 206, 266]
  - rect: [2318, 428, 235, 205]
  - rect: [2411, 1324, 254, 360]
  - rect: [2339, 2310, 234, 380]
  - rect: [2828, 900, 361, 247]
  - rect: [2925, 1822, 199, 259]
  - rect: [2828, 2316, 335, 367]
  - rect: [3317, 350, 227, 285]
  - rect: [3385, 810, 256, 380]
  - rect: [3317, 1323, 371, 349]
  - rect: [3385, 1821, 285, 233]
  - rect: [3389, 2354, 269, 333]
  - rect: [3822, 814, 368, 375]
  - rect: [3816, 1955, 374, 205]
  - rect: [4318, 356, 372, 260]
  - rect: [4317, 925, 347, 252]
  - rect: [4320, 1312, 343, 375]
  - rect: [4392, 1922, 292, 218]
  - rect: [4423, 2388, 197, 225]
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
  start: [188, 2069]
- name: firetruck1
  type: firetruck
  start: [1737, 781]
- name: ambulance1
  type: ambulance
  start: [208, 2069]
- name: ambulance2
  type: ambulance
  start: [1757, 781]
- name: dumptruck2
  type: dumptruck
  start: [228, 2069]
- name: ambulance3
  type: ambulance
  start: [1777, 781]
- name: firetruck2
  type: firetruck
  start: [248, 2069]
- name: ambulance4
  type: ambulance
  start: [1797, 781]
- name: dumptruck3
  type: dumptruck
  start: [188, 2089]
- name: ambulance5
  type: ambulance
  start: [1737, 801]
tasks:
- name: D1
  kind: large_debris
  origin: [2158, 2873]
  destination: [4900, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D2
  kind: large_debris
  origin: [4783, 506]
  destination: [4900, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D3
  kind: large_debris
  origin: [2804, 2511]
  destination: [4900, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D4
  kind: small_debris
  origin: [1318, 931]
  destination: [4900, 100]
  duration: 280
  requires: {capacity: 650, arm: 1, forklift: 1}
- name: D5
  kind: small_debris
  origin: [4401, 756]
  destination: [4900, 100]
  duration: 280
  requires: {capacity: 550, arm: 1, forklift: 1}
- name: D6
  kind: small_debris
  origin: [1462, 2642]
  destination: [4900, 100]
  duration: 350
  requires: {capacity: 1100, arm: 1, forklift: 1}
- name: D7
  kind: small_debris
  origin: [2765, 2520]
  destination: [4900, 100]
  duration: 390
  requires: {capacity: 500, arm: 1, forklift: 1}
- name: D8
  kind: small_debris
  origin: [2796, 1519]
  destination: [4900, 100]
  duration: 290
  requires: {capacity: 800, arm: 1, forklift: 1}
- name: D9
  kind: small_debris
  origin: [4058, 2718]
  destination: [4900, 100]
  duration: 350
  requires: {capacity: 1000, arm: 1, forklift: 1}
- name: D10
  kind: small_debris
  origin: [4749, 2109]
  destination: [4900, 100]
  duration: 310
  requires: {capacity: 550, arm: 1, forklift: 1}
- name: D11
  kind: small_debris
  origin: [2757, 798]
  destination: [4900, 100]
  duration: 350
  requires: {capacity: 500, arm: 1, forklift: 1}
- name: C1
  kind: setup_camp
  origin: [4206, 3103]
  duration: 900
  requires: {capacity: 2000, arm: 1}
- name: C2
  kind: setup_camp
  origin: [762, 2698]
  duration: 900
  requires: {capacity: 2000, arm: 1}
- name: H1
  kind: rescue_human
  origin: [2041, 184]
  destination: [100, 3233]
  duration: 290
  requires: {capacity: 200, stretcher: 1}
- name: H2
  kind: rescue_human
  origin: [2957, 2709]
  destination: [100, 3233]
  duration: 280
  requires: {capacity: 140, stretcher: 1}
- name: H3
  kind: rescue_human
  origin: [4116, 416]
  destination: [100, 3233]
  duration: 180
  requires: {capacity: 110, stretcher: 1}
- name: H4
  kind: rescue_human
  origin: [2618, 935]
  destination: [100, 3233]
  duration: 300
  requires: {capacity: 170, stretcher: 1}
- name: H5
  kind: rescue_human
  origin: [4674, 2589]
  destination: [100, 3233]
  duration: 190
  requires: {capacity: 100, stretcher: 1}
- name: B1
  kind: defuse_bomb
  origin: [2048, 242]
  duration: 440
  requires: {arm: 1}
- name: B2
  kind: defuse_bomb
  origin: [2155, 1065]
  duration: 450
  requires: {arm: 1}
precedence:
- [C1, H1]
- [C2, H2]
- [C1, H3]
- [C2, H4]
- [C2, H5]
