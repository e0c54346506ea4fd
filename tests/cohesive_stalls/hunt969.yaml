name: hunt969
seed: 969
map: {width: 12, height: 13, explore_time: [1, 10], blocked: [[0, 3], [8, 6], [10, 6]]}
robots: {count: 8, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
