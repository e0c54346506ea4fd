name: hunt85
seed: 85
map: {width: 9, height: 14, explore_time: [1, 3], blocked: [[3, 7], [3, 10], [5, 9], [6, 1], [6, 8], [7, 9], [8, 3]]}
robots: {count: 9, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
