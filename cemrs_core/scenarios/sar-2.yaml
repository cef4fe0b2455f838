format: 1
name: 'sar-2: search and rescue in town, layout 2'
traits: [capacity, stretcher, arm, forklift]
map:
  bounds: [0, 0, 3000, 2000]
  obstacles:
  - rect: [300, 300, 400, 250]
  - rect: [900, 200, 300, 400]
  - rect: [1500, 250, 450, 200]
  - rect: [2250, 150, 350, 350]
  - rect: [200, 900, 300, 450]
  - rect: [800, 850, 500, 200]
  - polygon:
    - [1500, 800]
    - [2000, 800]
    - [2000, 1300]
    - [1850, 1300]
    - [1850, 950]
    - [1500, 950]
  - rect: [2300, 800, 400, 300]
  - rect: [700, 1350, 300, 350]
  - rect: [1250, 1400, 450, 250]
  - polygon:
    - [2200, 1450]
    - [2600, 1400]
    - [2750, 1650]
    - [2350, 1800]
  - rect: [1100, 1100, 200, 150]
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
  start: [2433, 619]
- name: firetruck1
  type: firetruck
  start: [2453, 619]
- name: firetruck2
  type: firetruck
  start: [2473, 619]
- name: ambulance1
  type: ambulance
  start: [2493, 619]
tasks:
- name: D1
  kind: small_debris
  origin: [2920, 516]
  destination: [2900, 100]
  duration: 270
  requires: {capacity: 550, arm: 1, forklift: 1}
- name: D2
  kind: small_debris
  origin: [1055, 1525]
  destination: [2900, 100]
  duration: 420
  requires: {capacity: 900, arm: 1, forklift: 1}
- name: D3
  kind: large_debris
  origin: [2722, 1929]
  destination: [2900, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: H1
  kind: rescue_human
  origin: [2716, 365]
  destination: [100, 1900]
  duration: 250
  requires: {capacity: 150, stretcher: 1}
- name: H2
  kind: rescue_human
  origin: [2150, 1788]
  destination: [100, 1900]
  duration: 260
  requires: {capacity: 100, stretcher: 1}
- name: C1
  kind: setup_camp
  origin: [1824, 162]
  duration: 900
  requires: {capacity: 2000, arm: 1}
- name: B1
  kind: defuse_bomb
  origin: [2200, 1137]
  duration: 480
  requires: {arm: 1}
precedence:
- [C1, H1]
- [C1, H2]
