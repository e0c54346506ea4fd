#include "hexswarm/behaviors/roaming_allocation.hpp"

#include <algorithm>
#include <stdexcept>
#include <tuple>

#include "hexswarm/api/registry.hpp"

namespace hexswarm {

namespace {

// Steps before a robot that declined is asked again (its status may have changed by then).
constexpr int kRetrySteps = 10;
// Delivery rounds within one tick beyond which the protocol must be looping: a bug, not a run.
constexpr int kMaxRounds = 10000;

bool working(Period p) { return p == Period::Approaching || p == Period::Solving; }
bool leading(Period p) { return p == Period::Arriving || p == Period::Planning || p == Period::Solving; }

}  // namespace

std::map<std::string, std::uint64_t> RoamingAllocation::counters() const {
  std::map<std::string, std::uint64_t> out = counts_;
  if (patrol_.legs() > 0) out["patrols"] = patrol_.legs();
  return out;
}

void RoamingAllocation::plan(const TaskView& view, std::vector<Assignment>& assignments) {
  v_ = &view;
  as_ = &assignments;
  const auto n = static_cast<RobotId>(assignments.size());
  roamers_.resize(assignments.size());
  noticed_.resize(view.tasks.size());
  std::vector<int> fresh;  // tasks found since the last tick, for their finders to act on
  for (int i = 0; i < static_cast<int>(view.tasks.size()); ++i)
    if (view.tasks[i].found_at >= 0 && !noticed_[i]) {
      noticed_[i] = 1;
      // A rescue found too late: its finder, on the cell, sees the civilian dead and has nothing to lead.
      if (!view.tasks[i].closed()) fresh.push_back(i);
    }
  for (RobotId r = 0; r < n; ++r) {
    if (view.alive[r]) {
      step(r, fresh);
    } else {
      assignments[r] = Assignment{};
      roamers_[r] = Roamer{};
    }
  }
  for (int round = 0;; ++round) {
    const std::vector<Message> delivered = view.courier.deliver(view.now, view.topology);
    if (delivered.empty()) break;
    if (round > kMaxRounds) throw std::logic_error("roaming: messages never settle within a tick");
    for (const Message& m : delivered) receive(m);
  }
}

// ---- the rule table (see the header), evaluated by each robot on its own view once per tick ----

void RoamingAllocation::step(RobotId r, const std::vector<int>& fresh) {
  Assignment& a = (*as_)[r];
  const CellId here = v_->robot_cells[r];
  if (a.hired()) {
    const Task& task = v_->tasks[a.task];
    if (task.unsolvable) {
      ++counts_["called_off"];
      release(r);
    } else if (task.closed() && task.on_site(here)) {
      release(r);
    }
  }
  // One transition per rule per tick: arrivals are judged on the period the robot began the tick in.
  const Period before = a.period;
  if (a.period == Period::Arriving && here == a.slot) start_planning(r);
  if (a.period == Period::Approaching && here == a.slot) a.period = Period::Solving;
  for (const int i : fresh) {
    if (v_->tasks[i].finder != r) continue;
    if (a.period == Period::Exploring && v_->tasks[i].needs_of(v_->robot_types[r]) > 0) {
      lead(r, i, kNoRobot);
    } else {
      roamers_[r].handovers.push_back(Handover{i, kNoRobot, -1, {}, -1});
      ++counts_["handovers"];
    }
  }
  if (a.hired() && !leads(r) && a.period == Period::Solving && leader_gone(r) && first_on_site(r)) take_over(r);
  if (a.hired() && a.period != Period::Approaching && a.period != Period::Arriving) watch_work(r);
  if (leads(r) && (before == Period::Planning || before == Period::Solving)) tend_group(r);
  tend_handovers(r);
  tend_dismissed(r);
  if (!a.hired()) a.slot = seek(r);
}

// The oldest task r knows of (its status map's tasks seen) that it has not heard closed, that needs its
// type, and that it has not visited or left lately; -1 if none.
int RoamingAllocation::seen_task(RobotId r) const {
  const Roamer& me = roamers_[r];
  int best = -1;
  for (const TaskSeen& t : v_->knowledge.view(r).tasks_seen()) {
    if (t.closed) continue;
    const auto i = static_cast<int>(
        std::find_if(v_->tasks.begin(), v_->tasks.end(),
                     [&](const Task& x) { return x.cell == t.cell && x.found_at == t.found_at; }) -
        v_->tasks.begin());
    const Task& task = v_->tasks[i];
    if (task.unsolvable || task.needs_of(v_->robot_types[r]) == 0) continue;
    if (const auto v = me.visited.find(i); v != me.visited.end() && v->second > v_->now) continue;
    if (const auto s = me.shunned.find(i); s != me.shunned.end() && s->second > v_->now) continue;
    if (best < 0 || std::pair(rank_key(task, rank_), task.cell) <
                        std::pair(rank_key(v_->tasks[best], rank_), v_->tasks[best].cell))
      best = i;
  }
  return best;
}

// A free robot that believes every cell explored goes to the seen task seen_task() picks, and otherwise
// looks for the robots it has lost contact with, at the cells where it last heard of them, nearest first:
// leaders parked at their sites in other networks can hire only robots they hear. It looks for each once per news of
// it, and in a round it skips robots it has heard free since the round began: they are searching too, not parked. When
// it has looked everywhere it knows of, it patrols one leg to a random cell (patrol.hpp), and then begins a new round.
// Without the patrol legs, free robots chase each other's last cells for ever and never search again the
// cells where new tasks appear (scenarios/aftershock.yaml: 10 of 30 seeds hit the tick limit).
CellId RoamingAllocation::seek(RobotId r) {
  if (!Patrol::due(*v_, r)) return kNoCell;
  Roamer& me = roamers_[r];
  const CellId here = v_->robot_cells[r];
  int seen = seen_task(r);
  if (seen >= 0 && here == v_->tasks[seen].cell) {
    // Reached: the group's leader there, if it lacks r's type, hired it on the way in. On to the next.
    me.visited[seen] = v_->now + stall();
    seen = seen_task(r);
  }
  if (seen >= 0) return v_->tasks[seen].cell;
  const Belief& b = v_->knowledge.view(r);
  std::map<RobotId, Tick>& looked = me.looked_for;
  if (me.round_from < 0) me.round_from = v_->now;  // the first round
  for (;;) {
    RobotId best = kNoRobot;
    for (RobotId o = 0; o < static_cast<RobotId>(as_->size()); ++o) {
      const TableEntry& e = b.entry(o);
      if (o == r || e.listed || e.heard < 0 || e.cell == kNoCell) continue;
      if (e.period == Period::Exploring && e.heard >= me.round_from) continue;
      if (const auto l = looked.find(o); l != looked.end() && l->second >= e.heard) continue;
      if (best == kNoRobot || v_->map.distance(here, e.cell) < v_->map.distance(here, b.entry(best).cell)) best = o;
    }
    if (best == kNoRobot) {
      if (patrol_.target(r) == here) me.round_from = v_->now;  // a leg done: the next round begins
      return patrol_.next(*v_, r);
    }
    if (b.entry(best).cell != here) {
      if ((*as_)[r].slot != b.entry(best).cell) ++counts_["searches"];
      return b.entry(best).cell;
    }
    looked[best] = b.entry(best).heard;  // it is not here any more
  }
}

// On the site: a group that has not worked for stall() ticks is short of robots nobody here can reach.
// An assignee leaves it (it may be what another group lacks); a leader waits twice as long, then
// dissolves its group and keeps the task, to lead it again, or hand it over, after stall() ticks.
void RoamingAllocation::watch_work(RobotId r) {
  Roamer& me = roamers_[r];
  const Assignment& a = (*as_)[r];
  const Task& task = v_->tasks[a.task];
  if (task.progress != me.seen_progress || me.idle_since < me.joined_at) {
    me.seen_progress = task.progress;
    me.idle_since = v_->now;
    return;
  }
  const Tick idle = v_->now - me.idle_since;
  if (!leads(r) && idle >= stall()) {
    ++counts_["withdrawn_idle"];
    me.shunned[a.task] = v_->now + stall();
    send(Message::Kind::Withdraw, r, a.leader, a.task);
    release(r);
  } else if (leads(r) && idle >= 2 * stall()) {
    ++counts_["given_up"];
    dissolve(r);
  }
}

Tick RoamingAllocation::stall() const {
  return static_cast<Tick>(v_->map.width() + v_->map.height()) * v_->ticks_per_step;
}

Tick RoamingAllocation::retry() const { return static_cast<Tick>(kRetrySteps) * v_->ticks_per_step; }

void RoamingAllocation::receive(const Message& m) {
  const RobotId r = m.to;
  Assignment& a = (*as_)[r];
  Roamer& me = roamers_[r];
  using K = Message::Kind;
  switch (m.kind) {
    case K::Hire:
      if (a.task == m.task && leads(r)) {
        // Two leaders of one task: the lower id keeps it.
        if (m.from > r) {
          send(K::Decline, r, m.from, m.task, kNoCell, false, true);
          break;
        }
        ++counts_["yields"];
        dissolve(r);
        join(r, m.task, m.slot, m.from);
        send(K::Accept, r, m.from, m.task);
      } else if (a.task == m.task) {
        join(r, m.task, m.slot, m.from);  // a new leader of its own task, or a Hire sent again
        send(K::Accept, r, m.from, m.task);
      } else if (willing(r, m.task)) {
        if (a.hired()) withdraw(r);
        join(r, m.task, m.slot, m.from);
        send(K::Accept, r, m.from, m.task);
      } else {
        send(K::Decline, r, m.from, m.task);
      }
      break;
    case K::Lead:
      if (a.task == m.task) {
        if (!leads(r)) lead(r, m.task, m.from);
        me.principal = m.from;
        send(K::Accept, r, m.from, m.task, kNoCell, true);
      } else if (a.period == Period::Exploring && willing(r, m.task)) {
        lead(r, m.task, m.from);
        send(K::Accept, r, m.from, m.task, kNoCell, true);
      } else {
        send(K::Decline, r, m.from, m.task, kNoCell, true);
      }
      break;
    case K::Accept:
      if (m.lead) {
        const auto h = std::find_if(me.handovers.begin(), me.handovers.end(),
                                    [&](const Handover& x) { return x.task == m.task && x.candidate == m.from; });
        if (h != me.handovers.end()) {
          me.handed_to[m.task] = m.from;
          me.handovers.erase(h);
        } else if (me.handed_to.count(m.task) == 0 || me.handed_to[m.task] != m.from) {
          send(K::Cancel, r, m.from, m.task);  // a second leader, from a request given up on
        }
      } else if (Post* p = post_of(r, m.task, m.from)) {
        if (!p->accepted) p->accepted_at = v_->now;
        p->accepted = true;
      } else {
        send(K::Cancel, r, m.from, m.task);  // its post went to another robot meanwhile
      }
      break;
    case K::Decline:
      if (m.lead) {
        for (Handover& h : me.handovers)
          if (h.task == m.task && h.candidate == m.from) {
            h.declined[m.from] = v_->now + retry();
            h.candidate = kNoRobot;
          }
      } else if (Post* p = post_of(r, m.task, m.from)) {
        if (m.leads && m.from < r) {
          ++counts_["yields"];
          dissolve(r);
          break;
        }
        *p = Post{p->type, p->slot};
        me.declined[m.from] = v_->now + retry();
      }
      break;
    case K::Cancel:
      if (a.task != m.task || me.principal != m.from) break;
      ++counts_["cancelled"];
      if (leads(r))
        dissolve(r);
      else
        release(r);
      break;
    case K::Withdraw:
      if (Post* p = post_of(r, m.task, m.from)) {
        *p = Post{p->type, p->slot};
        me.declined[m.from] = v_->now + stall();  // it left for a reason; ask others first
      }
      break;
  }
}

// ---- transitions ----

void RoamingAllocation::lead(RobotId r, int task, RobotId principal) {
  (*as_)[r] = {Period::Arriving, task, v_->tasks[task].cell, r};
  Roamer& me = roamers_[r];
  me.principal = principal;
  me.joined_at = v_->now;
  me.posts.clear();
  me.declined.clear();
}

void RoamingAllocation::join(RobotId r, int task, CellId slot, RobotId leader) {
  const Period p = v_->robot_cells[r] == slot ? Period::Solving : Period::Approaching;
  (*as_)[r] = {p, task, slot, leader};
  Roamer& me = roamers_[r];
  me.principal = leader;
  me.joined_at = v_->now;
  me.posts.clear();
}

// One post per robot the task needs: the leader's own on its cell, the others on the rest of the site.
void RoamingAllocation::start_planning(RobotId r) {
  Assignment& a = (*as_)[r];
  const Task& task = v_->tasks[a.task];
  Roamer& me = roamers_[r];
  me.posts.clear();
  me.posts.push_back({v_->robot_types[r], a.slot, r, true, v_->now, v_->now});
  std::vector<CellId> slots;
  for (const CellId c : task.site)
    if (c != a.slot) slots.push_back(c);
  std::size_t next = 0;
  for (const auto& [type, count] : task.needs)
    for (int k = type == v_->robot_types[r] ? 1 : 0; k < count; ++k) me.posts.push_back({type, slots[next++]});
  a.period = Period::Planning;
}

void RoamingAllocation::take_over(RobotId r) {
  ++counts_["takeovers"];
  Assignment& a = (*as_)[r];
  const Task& task = v_->tasks[a.task];
  a.leader = r;
  roamers_[r].principal = kNoRobot;
  roamers_[r].joined_at = v_->now;
  start_planning(r);
  // Robots the table shows on the site, or on their way to it, keep their places if the plan has them.
  const Belief& b = v_->knowledge.view(r);
  for (RobotId o = 0; o < static_cast<RobotId>(as_->size()); ++o) {
    const TableEntry& e = b.entry(o);
    if (o == r || !e.listed || !working(e.period) || !(task.on_site(e.cell) || task.on_site(e.target))) continue;
    for (Post& p : roamers_[r].posts)
      if (p.holder == kNoRobot && p.type == v_->robot_types[o]) {
        ask(r, p, o);
        break;
      }
  }
}

void RoamingAllocation::withdraw(RobotId r) {
  const Assignment& a = (*as_)[r];
  if (leads(r)) {
    ++counts_["preempted_leaders"];
    dissolve(r);
  } else {
    ++counts_["preempted"];
    send(Message::Kind::Withdraw, r, a.leader, a.task);
    release(r);
  }
}

// A leader lets its group go. It keeps the task, to lead it again or hand it over after stall() ticks:
// whatever the reason it stops leading (pre-empted, given up, yielding to a rival, called back), only
// the robots working on a task know of it, and a task nobody knows of would never be solved.
void RoamingAllocation::dissolve(RobotId r) {
  const int task = (*as_)[r].task;
  for (const Post& p : roamers_[r].posts)
    if (p.holder != kNoRobot && p.holder != r) send(Message::Kind::Cancel, r, p.holder, task);
  roamers_[r].handovers.push_back(Handover{task, kNoRobot, -1, {}, v_->now + stall()});
  release(r);
}

void RoamingAllocation::release(RobotId r) {
  (*as_)[r] = Assignment{};
  Roamer& me = roamers_[r];
  me.principal = kNoRobot;
  me.posts.clear();
  me.declined.clear();
}

// ---- upkeep ----

void RoamingAllocation::tend_group(RobotId r) {
  Assignment& a = (*as_)[r];
  Roamer& me = roamers_[r];
  const Task& task = v_->tasks[a.task];
  const Belief& b = v_->knowledge.view(r);
  for (Post& p : me.posts) {
    if (p.holder == kNoRobot || p.holder == r) continue;
    const TableEntry& e = b.entry(p.holder);
    if (!e.listed) {
      me.dismissed.push_back({p.holder, a.task, v_->now});
      p = Post{p.type, p.slot};
      ++counts_["vacated"];
    } else if (p.accepted && e.heard > p.accepted_at &&
               (!working(e.period) ||
                (e.activity != Activity::Exploring && e.target != kNoCell && !task.on_site(e.target)))) {
      p = Post{p.type, p.slot};  // it works elsewhere now (a Withdraw lost on the way)
      ++counts_["vacated"];
    } else if (!p.accepted && v_->now - p.asked_at >= patience(r, p.holder)) {
      ++counts_["sent_again"];
      p.asked_at = v_->now;
      send(Message::Kind::Hire, r, p.holder, a.task, p.slot);
    }
  }
  for (Post& p : me.posts) {
    if (p.holder != kNoRobot) continue;
    RobotId o = candidate(r, p.type, p.slot, true, me.declined);
    if (o == kNoRobot) o = candidate(r, p.type, p.slot, false, me.declined);
    if (o != kNoRobot) ask(r, p, o);
  }
  const bool whole = std::all_of(me.posts.begin(), me.posts.end(), [](const Post& p) { return p.accepted; });
  a.period = whole ? Period::Solving : Period::Planning;
}

void RoamingAllocation::tend_handovers(RobotId r) {
  Roamer& me = roamers_[r];
  const Belief& b = v_->knowledge.view(r);
  for (auto h = me.handovers.begin(); h != me.handovers.end();) {
    const Task& task = v_->tasks[h->task];
    if (v_->now < h->resume_at) {
      ++h;
      continue;
    }
    if (h->candidate != kNoRobot) {
      if (v_->now - h->asked_at < patience(r, h->candidate)) {
        ++h;
        continue;
      }
      if (b.entry(h->candidate).listed) {
        ++counts_["sent_again"];
        h->asked_at = v_->now;
        send(Message::Kind::Lead, r, h->candidate, h->task, kNoCell, true);
        ++h;
        continue;
      }
      me.dismissed.push_back({h->candidate, h->task, v_->now});
      h->candidate = kNoRobot;
    }
    // Free again itself, and of a type the task needs: it leads the task it holds.
    if ((*as_)[r].period == Period::Exploring && task.needs_of(v_->robot_types[r]) > 0) {
      const int i = h->task;
      me.handovers.erase(h);
      lead(r, i, kNoRobot);
      return;
    }
    RobotId best = kNoRobot;
    for (const auto& [type, count] : task.needs) {
      const RobotId o = candidate(r, type, task.cell, true, h->declined);
      if (o != kNoRobot &&
          (best == kNoRobot || std::make_pair(v_->map.distance(b.entry(o).cell, task.cell), o) <
                                   std::make_pair(v_->map.distance(b.entry(best).cell, task.cell), best)))
        best = o;
    }
    if (best != kNoRobot) {
      h->candidate = best;
      h->asked_at = v_->now;
      send(Message::Kind::Lead, r, best, h->task, kNoCell, true);
    }
    ++h;
  }
}

void RoamingAllocation::tend_dismissed(RobotId r) {
  Roamer& me = roamers_[r];
  const Belief& b = v_->knowledge.view(r);
  std::erase_if(me.dismissed, [&](const Dismissal& d) {
    const TableEntry& e = b.entry(d.robot);
    if (!e.listed || e.heard <= d.since) return false;
    send(Message::Kind::Cancel, r, d.robot, d.task);
    return true;
  });
}

void RoamingAllocation::ask(RobotId r, Post& post, RobotId o) {
  ++counts_["hires"];
  post.holder = o;
  post.accepted = false;
  post.asked_at = v_->now;
  send(Message::Kind::Hire, r, o, (*as_)[r].task, post.slot);
}

// The robot of `type` that r's table shows nearest `near` (hex distance from where it was last heard,
// then the lowest id): only free ones, or only ones that work elsewhere. Not asked: robots r is already
// asking or dismissed, and robots that declined within kRetrySteps.
RobotId RoamingAllocation::candidate(RobotId r, const std::string& type, CellId near, bool free_only,
                                     const std::map<RobotId, Tick>& declined) const {
  const Roamer& me = roamers_[r];
  const Belief& b = v_->knowledge.view(r);
  RobotId best = kNoRobot;
  int best_distance = 0;
  for (RobotId o = 0; o < static_cast<RobotId>(as_->size()); ++o) {
    const TableEntry& e = b.entry(o);
    if (o == r || !e.listed || v_->robot_types[o] != type) continue;
    if ((e.period == Period::Exploring) != free_only) continue;
    if (const auto d = declined.find(o); d != declined.end() && v_->now < d->second) continue;
    if (std::any_of(me.posts.begin(), me.posts.end(), [&](const Post& p) { return p.holder == o; })) continue;
    if (std::any_of(me.handovers.begin(), me.handovers.end(), [&](const Handover& h) { return h.candidate == o; }))
      continue;
    if (std::any_of(me.dismissed.begin(), me.dismissed.end(), [&](const Dismissal& d) { return d.robot == o; }))
      continue;
    const int distance = v_->map.distance(e.cell, near);
    if (best == kNoRobot || distance < best_distance) {
      best = o;
      best_distance = distance;
    }
  }
  return best;
}

// ---- views ----

bool RoamingAllocation::leader_gone(RobotId r) const {
  const TableEntry& e = v_->knowledge.view(r).entry((*as_)[r].leader);
  return !e.listed || (e.heard > roamers_[r].joined_at && !leading(e.period));
}

// No robot of a lower id is solving or planning on r's task's site, as far as r's table shows.
bool RoamingAllocation::first_on_site(RobotId r) const {
  const Task& task = v_->tasks[(*as_)[r].task];
  const Belief& b = v_->knowledge.view(r);
  for (RobotId o = 0; o < r; ++o) {
    const TableEntry& e = b.entry(o);
    if (e.listed && (e.period == Period::Solving || e.period == Period::Planning) && task.on_site(e.cell)) return false;
  }
  return true;
}

bool RoamingAllocation::willing(RobotId r, int task) const {
  const Assignment& a = (*as_)[r];
  if (v_->tasks[task].needs_of(v_->robot_types[r]) == 0) return false;
  if (const auto s = roamers_[r].shunned.find(task); s != roamers_[r].shunned.end() && v_->now < s->second)
    return false;
  return a.period == Period::Exploring || (a.hired() && older(task, a.task));
}

bool RoamingAllocation::older(int a, int b) const {
  return std::make_pair(rank_key(v_->tasks[a], rank_), a) < std::make_pair(rank_key(v_->tasks[b], rank_), b);
}

// Ticks to wait for an answer from o: there and back at one hop per cell of distance, plus two steps.
Tick RoamingAllocation::patience(RobotId r, RobotId o) const {
  const TableEntry& e = v_->knowledge.view(r).entry(o);
  const int hops = e.cell == kNoCell ? 1 : std::max(1, v_->map.distance(v_->robot_cells[r], e.cell));
  return 2 * hops * v_->hop_latency + 2 * static_cast<Tick>(v_->ticks_per_step);
}

RoamingAllocation::Post* RoamingAllocation::post_of(RobotId r, int task, RobotId holder) {
  if ((*as_)[r].task != task || !leads(r)) return nullptr;
  for (Post& p : roamers_[r].posts)
    if (p.holder == holder) return &p;
  return nullptr;
}

void RoamingAllocation::send(Message::Kind kind, RobotId from, RobotId to, int task, CellId slot, bool lead,
                             bool leads) {
  v_->courier.send(v_->now, {kind, from, to, task, slot, lead, leads});
}

AllocatorInfo roaming_info() {
  return {"roaming",
          "the paper's sub-task period roaming: robots hire each other for tasks over the ad hoc network",
          task_rank_schema(),
          [](const Options& o) { return std::make_unique<RoamingAllocation>(task_rank(o.word("rank"))); }};
}

}  // namespace hexswarm
