name: hunt140
seed: 140
map: {width: 7, height: 5, explore_time: [1, 3], blocked: [[5, 0], [5, 2], [5, 3], [5, 4]]}
robots: {count: 7, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
