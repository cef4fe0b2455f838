format: 1
name: districts-4x7-seed0
traits: [capacity, arm, sensor]
map:
  bounds: [0, 0, 4000, 4000]
  obstacles:
  - rect: [903, 2866, 66, 101]
  - rect: [854, 3080, 118, 91]
  - rect: [1098, 2859, 67, 70]
  - rect: [1056, 3072, 100, 96]
  - rect: [2594, 2599, 66, 65]
  - rect: [2574, 2993, 107, 95]
  - rect: [2951, 2570, 129, 122]
  - rect: [2956, 2782, 112, 89]
robot_types:
  truck:
    speed: 5
    traits: {capacity: 2500, arm: 1}
  van:
    speed: 9
    traits: {capacity: 800}
  scout:
    speed: 11
    traits: {capacity: 100, sensor: 1}
robots:
- name: truck1
  type: truck
  start: [2000, 2000]
- name: van1
  type: van
  start: [2020, 2000]
- name: scout1
  type: scout
  start: [2040, 2000]
- name: scout2
  type: scout
  start: [2060, 2000]
tasks:
- name: A1
  kind: clear
  origin: [899, 2849]
  duration: 550
  requires: {capacity: 1500, arm: 1}
- name: B2
  kind: clear
  origin: [2989, 3005]
  duration: 570
  requires: {capacity: 700, arm: 1}
- name: A3
  kind: clear
  origin: [643, 2967]
  duration: 340
  requires: {capacity: 2700, arm: 1}
- name: A4
  kind: deliver
  origin: [878, 3046]
  destination: [746, 3083]
  duration: 60
  requires: {capacity: 550}
- name: B5
  kind: clear
  origin: [2759, 3098]
  duration: 320
  requires: {capacity: 2100, arm: 1}
- name: A6
  kind: clear
  origin: [1011, 3158]
  duration: 360
  requires: {capacity: 2400, arm: 1}
- name: B7
  kind: clear
  origin: [3082, 2912]
  duration: 330
  requires: {capacity: 1800, arm: 1}
