# The earthquake's team on the same map, in the paper's dynamic environment (4.4: "no one can predict ...
# the time the tasks will appear"): six tasks are there from the start, six more appear later at listed
# steps, and four are drawn from the seed, each appearing at a step drawn from [100, 1200]. A task that
# appears in a cell already searched is found by the first robot that stands on the cell; robots that
# have explored everything patrol random cells to find them (behaviors/include/hexswarm/behaviors/patrol.hpp).
#   hexswarm run scenarios/aftershock.yaml
name: aftershock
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
  - {cell: [1, 1], needs: {digger: 2}, duration: 20, appears: 200}
  - {cell: [8, 6], needs: {digger: 3, medic: 1}, duration: 40, appears: 400}
  - {cell: [16, 8], needs: {medic: 2}, duration: 20, appears: 600}
  - {cell: [5, 10], needs: {scout: 2}, duration: 5, appears: 800}
  - {cell: [13, 17], needs: {digger: 2, scout: 1}, duration: 15, appears: 1000}
  - {cell: [0, 19], needs: {digger: 1, medic: 1}, duration: 10, appears: 1200}
random_tasks: {count: 4, needs: {digger: 1, scout: 1}, duration: [5, 20], appears: [100, 1200]}
