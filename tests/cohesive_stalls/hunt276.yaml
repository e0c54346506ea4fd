name: hunt276
seed: 276
map: {width: 11, height: 6, explore_time: [1, 3], blocked: [[3, 2], [4, 0], [5, 3], [6, 1], [7, 2]]}
robots: {count: 9, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
