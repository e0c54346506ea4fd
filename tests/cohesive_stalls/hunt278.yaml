name: hunt278
seed: 278
map: {width: 10, height: 12, explore_time: [1, 10], blocked: [[8, 0], [8, 1], [8, 2], [8, 4], [8, 6], [8, 7], [8, 8], [8, 9], [8, 10], [8, 11]]}
robots: {count: 20, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
