format: 1
name: districts-4x7-seed1
traits: [capacity, arm, sensor]
map:
  bounds: [0, 0, 4000, 4000]
  obstacles:
  - rect: [2917, 550, 127, 122]
  - rect: [2922, 750, 119, 107]
  - rect: [3137, 553, 66, 118]
  - rect: [3122, 804, 117, 73]
  - rect: [3127, 951, 73, 124]
  - rect: [3339, 751, 82, 97]
  - rect: [592, 3068, 129, 126]
  - rect: [798, 2884, 75, 84]
  - rect: [1005, 3081, 106, 112]
  - rect: [1015, 3292, 95, 95]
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
- name: van2
  type: van
  start: [2060, 2000]
tasks:
- name: A1
  kind: clear
  origin: [3363, 728]
  duration: 350
  requires: {capacity: 1700, arm: 1}
- name: B2
  kind: deliver
  origin: [606, 3231]
  destination: [1083, 3016]
  duration: 120
  requires: {capacity: 600}
- name: B3
  kind: clear
  origin: [721, 3333]
  duration: 500
  requires: {capacity: 1100, arm: 1}
- name: A4
  kind: deliver
  origin: [3313, 1112]
  destination: [3010, 929]
  duration: 140
  requires: {capacity: 700}
- name: B5
  kind: deliver
  origin: [647, 2855]
  destination: [846, 3037]
  duration: 170
  requires: {capacity: 700}
- name: B6
  kind: survey
  origin: [811, 3365]
  duration: 120
  requires: {sensor: 1}
- name: B7
  kind: survey
  origin: [829, 3382]
  duration: 390
  requires: {sensor: 1}
