name: hunt145
seed: 145
map: {width: 12, height: 13, explore_time: [1, 30], blocked: [[10, 5]]}
robots: {count: 3, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
