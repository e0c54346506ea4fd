name: hunt100
seed: 100
map: {width: 8, height: 12, explore_time: [1, 10], blocked: [[6, 0], [6, 1], [6, 2], [6, 3], [6, 4], [6, 6], [6, 7], [6, 8], [6, 9], [6, 10]]}
robots: {count: 17, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
