format: 1
name: grid-4x7-seed0
traits: [capacity, arm, sensor]
map: {grid: maps/grid-4x7-seed0.yaml}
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
  start: [36.25, 3.75]
- name: manipulator1
  type: manipulator
  start: [36.25, 4.25]
- name: legged1
  type: legged
  start: [35.75, 3.75]
- name: cart2
  type: cart
  start: [36.75, 3.75]
tasks:
- name: O1
  kind: open
  origin: [38.75, 36.75]
  duration: 100
  requires: {arm: 1}
- name: O2
  kind: open
  origin: [5.75, 23.75]
  duration: 100
  requires: {arm: 1}
- name: F3
  kind: fetch
  origin: [27.75, 33.25]
  destination: [58.75, 5.75]
  duration: 40
  requires: {capacity: 50}
- name: O4
  kind: open
  origin: [3.25, 46.25]
  duration: 70
  requires: {arm: 1}
- name: I5
  kind: inspect
  origin: [45.25, 29.75]
  duration: 100
  requires: {sensor: 1}
- name: F6
  kind: fetch
  origin: [64.75, 10.75]
  destination: [47.75, 6.25]
  duration: 30
  requires: {capacity: 20}
- name: F7
  kind: fetch
  origin: [63.75, 21.25]
  destination: [41.75, 42.25]
  duration: 90
  requires: {capacity: 80}
