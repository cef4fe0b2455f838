format: 1
name: grid-4x7-seed1
traits: [capacity, arm, sensor]
map: {grid: maps/grid-4x7-seed1.yaml}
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
  start: [2.25, 6.75]
- name: manipulator1
  type: manipulator
  start: [1.75, 6.75]
- name: legged1
  type: legged
  start: [2.75, 6.75]
- name: manipulator2
  type: manipulator
  start: [2.25, 6.25]
tasks:
- name: F1
  kind: fetch
  origin: [69.75, 32.25]
  destination: [50.25, 7.75]
  duration: 70
  requires: {capacity: 90}
- name: O2
  kind: open
  origin: [32.75, 1.75]
  duration: 150
  requires: {arm: 1}
- name: F3
  kind: fetch
  origin: [47.25, 22.25]
  destination: [32.25, 9.25]
  duration: 30
  requires: {capacity: 110}
- name: I4
  kind: inspect
  origin: [49.25, 6.25]
  duration: 40
  requires: {sensor: 1}
- name: I5
  kind: inspect
  origin: [12.75, 31.25]
  duration: 40
  requires: {sensor: 1}
- name: F6
  kind: fetch
  origin: [55.75, 38.75]
  destination: [17.25, 6.75]
  duration: 70
  requires: {capacity: 140}
- name: I7
  kind: inspect
  origin: [25.25, 33.75]
  duration: 70
  requires: {sensor: 1}
