name: hunt239
seed: 239
map: {width: 7, height: 8, explore_time: [1, 3], blocked: [[2, 6], [3, 0]]}
robots: {count: 7, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
