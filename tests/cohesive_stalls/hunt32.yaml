name: hunt32
seed: 32
map: {width: 7, height: 8, explore_time: [1, 3], blocked: [[0, 5], [3, 0], [4, 5], [5, 0]]}
robots: {count: 7, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
