name: hunt157
seed: 157
map: {width: 15, height: 12, explore_time: [1, 10], blocked: [[1, 0], [1, 1], [1, 2], [1, 3], [1, 4], [1, 6], [1, 7], [1, 8], [1, 9], [1, 10], [1, 11]]}
robots: {count: 17, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
