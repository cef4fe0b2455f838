format: 1
name: dag-4x7-seed1
traits: [capacity, forklift, arm, sensor]
map:
  bounds: [0, 0, 3200, 2133]
  obstacles:
  - rect: [251, 251, 264, 293]
  - rect: [255, 1122, 281, 213]
  - rect: [254, 1451, 247, 232]
  - rect: [670, 273, 276, 231]
  - rect: [666, 698, 168, 195]
  - rect: [734, 1068, 207, 210]
  - rect: [659, 1460, 152, 263]
  - rect: [1150, 252, 167, 298]
  - rect: [1148, 669, 194, 231]
  - rect: [1093, 1052, 198, 296]
  - rect: [1089, 1494, 214, 244]
  - rect: [1464, 250, 266, 288]
  - rect: [1457, 655, 281, 219]
  - rect: [1457, 1063, 266, 278]
  - rect: [1507, 1462, 202, 276]
  - rect: [1850, 255, 298, 263]
  - rect: [1882, 1056, 264, 268]
  - rect: [2267, 368, 222, 162]
  - rect: [2303, 1450, 243, 191]
  - rect: [2696, 285, 188, 258]
  - rect: [2706, 726, 220, 182]
robot_types:
  loader:
    speed: 4
    traits: {capacity: 3000, forklift: 1}
  rover:
    speed: 7
    traits: {capacity: 800, arm: 1}
  scout:
    speed: 10
    traits: {arm: 1, sensor: 1}
robots:
- name: loader1
  type: loader
  start: [49, 265]
- name: rover1
  type: rover
  start: [69, 265]
- name: scout1
  type: scout
  start: [89, 265]
- name: loader2
  type: loader
  start: [109, 265]
tasks:
- name: L1-1
  kind: fix
  origin: [1109, 1896]
  duration: 220
  requires: {arm: 1}
- name: L1-2
  kind: scan
  origin: [1884, 1888]
  duration: 60
  requires: {sensor: 1}
- name: L1-3
  kind: haul
  origin: [1451, 1947]
  destination: [1408, 2029]
  duration: 60
  requires: {capacity: 1200}
- name: L2-1
  kind: haul
  origin: [865, 532]
  destination: [1311, 944]
  duration: 80
  requires: {capacity: 600}
- name: L2-2
  kind: lift
  origin: [1019, 82]
  duration: 340
  requires: {capacity: 2000, forklift: 1}
- name: L3-1
  kind: scan
  origin: [1350, 1297]
  duration: 70
  requires: {sensor: 1}
- name: L3-2
  kind: haul
  origin: [2314, 350]
  destination: [2231, 311]
  duration: 100
  requires: {capacity: 600}
precedence:
- [L1-1, L2-1]
- [L1-2, L2-1]
- [L1-3, L2-1]
- [L1-1, L2-2]
- [L1-2, L2-2]
- [L2-1, L3-1]
- [L2-2, L3-1]
- [L2-1, L3-2]
- [L2-2, L3-2]
