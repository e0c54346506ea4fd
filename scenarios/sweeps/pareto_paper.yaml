# Speed against cohesion (docs/cohesive.md): completion / lower bound and largest_network_share of each
# strategy on the paper's team, gebea under each router consult, 30 paired seeds. The consult axis only
# changes gebea; the other strategies run at each point alike, and studies/pareto.py keeps one of each.
# Run: hexswarm sweep scenarios/sweeps/pareto_paper.yaml, then
#      python3 studies/pareto.py out/pareto_paper out/pareto_1000 --out docs/cohesive_pareto.png
sweep:
  scenario: ../paper_fig4.yaml
  axes:
    gebea.consult: [off, alarm, alarm_at_target]
  strategies: [gebea, parallel_alignment, frontier, cohesive]
  runs: 30
