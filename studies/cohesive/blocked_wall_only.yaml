# scenarios/blocked.yaml with only its wall (the collapsed block in the south-east open): what the wall
# alone costs cohesive's front (docs/cohesive.md, "Walls"). Run: hexswarm compare
# studies/cohesive/blocked_wall_only.yaml --runs 30 --strategies cohesive,parallel_alignment
name: blocked_wall_only
seed: 1
map:
  width: 20
  height: 20
  explore_time: [1, 30]
  blocked: [[10, 0], [10, 1], [10, 2], [10, 3], [10, 4], [10, 5], [10, 6],
            [10, 9], [10, 10], [10, 11], [10, 12], [10, 13], [10, 14], [10, 15], [10, 16]]
robots: {count: 10, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
