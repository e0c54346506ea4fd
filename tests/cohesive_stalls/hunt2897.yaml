name: hunt2897
seed: 2897
map: {width: 9, height: 9, explore_time: [1, 10], blocked: [[6, 0], [6, 2], [6, 3], [6, 4], [6, 5], [6, 6], [6, 7], [6, 8]]}
robots: {count: 8, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
