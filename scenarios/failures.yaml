# The paper scenario with robots failing: robot 4 at tick 200, and every live robot with a chance of
# 0.0005 per tick (its own random stream). Failed robots stop moving, exploring and transmitting;
# nobody is told, the others notice by missing hellos after comm.hello_timeout ticks.
name: failures
seed: 1
map:
  width: 20
  height: 20
  explore_time: [1, 30]
robots:
  count: 10
  start: line
strategy: gebea
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
gebea: {consult: alarm, stall: regroup}   # regroup: the paper's reconnection rule
failures: [{robot: 4, at: 200}, {rate: 0.0005}]
