name: hunt122
seed: 122
map: {width: 14, height: 8, explore_time: [1, 30], blocked: [[12, 0], [12, 1], [12, 2], [12, 4], [12, 5], [12, 6]]}
robots: {count: 22, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
