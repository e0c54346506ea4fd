name: hunt74
seed: 74
map: {width: 15, height: 13, explore_time: [1, 30], blocked: [[2, 3], [5, 1], [5, 4], [7, 2], [7, 8], [7, 12], [12, 4], [14, 4]]}
robots: {count: 10, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
