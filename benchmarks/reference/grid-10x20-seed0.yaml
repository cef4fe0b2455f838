format: 1
name: grid-10x20-seed0
traits: [capacity, arm, sensor]
map: {grid: maps/grid-10x20-seed0.yaml}
robot_types:
  cart:
    speed: 1
    traits: {capacity: 100}
  manipulator:
    speed: 0.8
    traits: {capacity: 30, arm: 1}
  legged:
    speed: 1.5
    traits: {capacity: 20, sensor: 1}
robots:
- name: cart1
  type: cart
  start: [70.75, 32.75]
- name: manipulator1
  type: manipulator
  start: [70.75, 33.25]
- name: legged1
  type: legged
  start: [70.25, 32.75]
- name: manipulator2
  type: manipulator
  start: [71.25, 32.75]
- name: manipulator3
  type: manipulator
  start: [70.75, 32.25]
- name: legged2
  type: legged
  start: [70.25, 33.25]
- name: legged3
  type: legged
  start: [71.25, 33.25]
- name: manipulator4
  type: manipulator
  start: [69.75, 32.75]
- name: legged4
  type: legged
  start: [70.25, 32.25]
- name: manipulator5
  type: manipulator
  start: [71.25, 32.25]
tasks:
- name: O1
  kind: open
  origin: [89.25, 51.25]
  duration: 160
  requires: {arm: 1}
- name: O2
  kind: open
  origin: [97.25, 47.75]
  duration: 150
  requires: {arm: 1}
- name: I3
  kind: inspect
  origin: [62.75, 5.25]
  duration: 120
  requires: {sensor: 1}
- name: F4
  kind: fetch
  origin: [97.25, 57.75]
  destination: [42.25, 18.25]
  duration: 90
  requires: {capacity: 140}
- name: I5
  kind: inspect
  origin: [19.75, 8.75]
  duration: 30
  requires: {sensor: 1}
- name: I6
  kind: inspect
  origin: [30.75, 60.75]
  duration: 120
  requires: {sensor: 1}
- name: I7
  kind: inspect
  origin: [71.75, 41.75]
  duration: 40
  requires: {sensor: 1}
- name: I8
  kind: inspect
  origin: [47.75, 41.25]
  duration: 110
  requires: {sensor: 1}
- name: I9
  kind: inspect
  origin: [82.75, 51.25]
  duration: 70
  requires: {sensor: 1}
- name: F10
  kind: fetch
  origin: [7.25, 6.75]
  destination: [12.75, 13.25]
  duration: 30
  requires: {capacity: 140}
- name: F11
  kind: fetch
  origin: [10.25, 37.75]
  destination: [41.75, 30.25]
  duration: 70
  requires: {capacity: 80}
- name: I12
  kind: inspect
  origin: [66.25, 20.75]
  duration: 30
  requires: {sensor: 1}
- name: I13
  kind: inspect
  origin: [24.25, 53.75]
  duration: 90
  requires: {sensor: 1}
- name: F14
  kind: fetch
  origin: [94.75, 5.25]
  destination: [32.75, 18.75]
  duration: 50
  requires: {capacity: 20}
- name: I15
  kind: inspect
  origin: [50.25, 56.25]
  duration: 80
  requires: {sensor: 1}
- name: I16
  kind: inspect
  origin: [41.25, 48.25]
  duration: 30
  requires: {sensor: 1}
- name: I17
  kind: inspect
  origin: [11.25, 25.25]
  duration: 30
  requires: {sensor: 1}
- name: F18
  kind: fetch
  origin: [45.25, 51.25]
  destination: [51.25, 37.75]
  duration: 90
  requires: {capacity: 150}
- name: O19
  kind: open
  origin: [49.75, 16.25]
  duration: 90
  requires: {arm: 1}
- name: F20
  kind: fetch
  origin: [57.75, 52.25]
  destination: [23.75, 7.25]
  duration: 40
  requires: {capacity: 50}
