# Search and rescue after an earthquake (paper 4.4): ten robots of three kinds explore the paper's
# 20 x 20 map and solve the tasks they find. A task is found only by exploring its cell, and is solved by
# robots of the types it needs standing on its site (the cell and its neighbours) for its duration.
#   hexswarm run scenarios/earthquake.yaml
# Tasks are allocated by the paper's sub-task period roaming: robots hire each other only through
# messages over the ad hoc network (rule table: behaviors/include/hexswarm/behaviors/roaming_allocation.hpp).
# The reference: --set task_allocation=oracle (global knowledge, nearest free capable robots at discovery).
name: earthquake
seed: 1
map:
  width: 20
  height: 20
  explore_time: [1, 30]
  blocked: [[9, 9], [10, 9], [9, 10], [10, 10]]
robots:
  - {type: scout, count: 4}
  - {type: digger, count: 4}
  - {type: medic, count: 2}
strategy: gebea
task_allocation: roaming
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
gebea: {consult: alarm}
tasks:
  - {cell: [3, 4], needs: {digger: 1}, duration: 10}
  - {cell: [15, 2], needs: {digger: 2}, duration: 20}
  - {cell: [6, 15], needs: {medic: 1}, duration: 15}
  - {cell: [12, 12], needs: {digger: 2, medic: 1}, duration: 30}
  - {cell: [18, 17], needs: {digger: 1, medic: 1}, duration: 25}
  - {cell: [2, 18], needs: {scout: 1, digger: 1}, duration: 10}
  - {cell: [8, 6], needs: {digger: 3, medic: 1}, duration: 40}
  - {cell: [16, 8], needs: {medic: 2}, duration: 20}
  - {cell: [5, 10], needs: {scout: 2}, duration: 5}
  - {cell: [13, 17], needs: {digger: 2, scout: 1}, duration: 15}
  - {cell: [19, 0], needs: {digger: 1}, duration: 10}
  - {cell: [1, 12], needs: {digger: 4, medic: 2}, duration: 60}
