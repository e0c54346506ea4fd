name: hunt41
seed: 41
map: {width: 12, height: 10, explore_time: [1, 10], blocked: [[7, 0], [7, 1], [7, 2], [7, 3], [7, 5], [7, 6], [7, 7], [7, 9]]}
robots: {count: 17, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
