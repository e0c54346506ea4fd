#pragma once
// The paper's sub-task period roaming (4.4): every robot is in one of five periods and moves between them
// by rules on its own view (what it senses, its status table, the messages it gets), and robots are hired
// only through messages over the ad hoc network (sim/courier.hpp: hop latency, loss, no route).
//
// The rule table. The paper gives its first two rules and elides the rest ("....."); the others are ours,
// each the smallest rule we found that the paper's narrative (figure 3 and the text after it) needs.
// "Utility positive" means: the robot's type is one the task needs, and it is free (exploring) or works
// for a younger task (found later; ties to the lower task index). With `roaming: {rank: urgency}` "older"
// reads "more urgent" throughout: the deadline the finder judged first (tasks without one last), then
// the time found; a static order every robot reads alike, so the wound-wait below still cannot deadlock.
//
//   period       on its own view                                  becomes      and does
//   exploring    explored a task's cell, utility positive        arriving     attaches, will lead  (paper)
//   exploring    a help request (Hire), utility positive         approaching  accepts              (paper)
//   any          explored a task's cell, utility not positive    unchanged    hands the task over: asks the
//                                                                             nearest free capable robot in
//                                                                             its table to lead it (Lead)
//   exploring    a Lead, its type needed                         arriving     accepts
//   arriving     on the task's cell                              planning     one post per robot the task
//                                                                             needs, its own filled; hires
//   planning     every post accepted                             solving      leads the group on site
//   solving      a post falls vacant (declined, unanswered       planning     hires again
//    (leader)    while its holder went unheard, withdrawn, or
//                its holder's status shows it working elsewhere)
//   approaching  on its slot                                     solving      waits for the group
//   committed    a Hire for an older task (wound-wait)           approaching  withdraws (tells its leader;
//                                                                             a leader dissolves its group)
//   committed    Cancel from whom it works for                   exploring    (a leader dissolves its group)
//   committed    on the site, the task closed (sensed: solved,   exploring
//                or its civilian dead)
//   solving      its leader unheard or no longer leading, and    planning     takes the lead: keeps the
//                it the lowest id of those solving on the site                robots on site, hires the rest
//   solving      the task not worked on for one map crossing    exploring    withdraws: tells its leader,
//    (assignee)  (width + height steps): its group lacks robots               shuns the task as long again
//                nobody here can reach
//   planning,    not worked on for two map crossings             exploring    dissolves its group
//   solving
//    (leader)
//
// A leader that dissolves its group, for whatever reason, keeps the task: after one map crossing it leads
// it again if it is free and of a needed type, and hands it over otherwise.
//   committed    the task called off (unsolvable)                exploring    (the world tells: a stand-in)
//   exploring    free, every cell explored as far as it knows,   exploring    goes to the task's cell (a
//                and a task seen (its status map) not heard                   leader there hires it if it
//                closed that needs its type and that it has not               lacks its type); the oldest
//                visited for a map crossing                                   such task first
//   exploring    free, and every cell explored as far as it      exploring    in rounds: goes looking for
//                knows, no such task                                          the robots it lost contact
//                                                                             with, where it last heard of
//                                                                             them (not those heard free
//                                                                             this round); then patrols one
//                                                                             leg to a random cell, where
//                                                                             it may find a task that
//                                                                             appeared since the search
//   other                                                        unchanged
//
// The leader hires for each vacant post the robot of its type that its status table shows free and
// nearest the post (hex distance from where it was last heard), and only when none is free, one that
// works elsewhere (which accepts only for an older task: so the oldest task always gets its robots, and
// groups that each hold robots the other needs cannot deadlock). An unanswered Hire or Lead is sent again
// while its addressee is still heard; once it is not, the post falls vacant and the addressee is told to
// leave (Cancel) when it is heard again, in case it had accepted after all. Two leaders of one task (a
// takeover on a stale view) settle by id: the higher one dissolves its group.
//
// Known limit: what a task needs lives only with the robots working on it; a leader that fails before any
// robot it hired has reached the site takes its task with it.
#include <map>
#include <vector>

#include "hexswarm/api/tasks.hpp"
#include "hexswarm/behaviors/patrol.hpp"

namespace hexswarm {

class RoamingAllocation final : public TaskAllocator {
 public:
  explicit RoamingAllocation(TaskRank rank = TaskRank::Found) : rank_(rank) {}
  std::string name() const override { return "roaming"; }
  void plan(const TaskView& view, std::vector<Assignment>& assignments) override;
  std::map<std::string, std::uint64_t> counters() const override;

 private:
  // One robot of the group a leader plans: the type it needs, where it works, who holds it.
  struct Post {
    std::string type;
    CellId slot = kNoCell;
    RobotId holder = kNoRobot;
    bool accepted = false;
    Tick asked_at = -1;
    Tick accepted_at = -1;
  };
  // A task a robot found (or was pre-empted from leading) and must pass to a leader.
  struct Handover {
    int task = -1;
    RobotId candidate = kNoRobot;
    Tick asked_at = -1;
    std::map<RobotId, Tick> declined;  // robot -> not asked again before
    Tick resume_at = -1;               // a task given up on rests until then
  };
  // A robot given up on while unheard: told to leave `task` once it is heard again after `since`.
  struct Dismissal {
    RobotId robot;
    int task;
    Tick since;
  };
  // A robot's own state beyond its Assignment.
  struct Roamer {
    RobotId principal = kNoRobot;      // whose Cancel it obeys: its leader, or the finder that handed it the task
    Tick joined_at = -1;               // news of its leader counts only from then on
    std::vector<Post> posts;           // while it leads
    std::map<RobotId, Tick> declined;  // robot -> not asked again before
    std::vector<Dismissal> dismissed;
    std::vector<Handover> handovers;
    std::map<int, RobotId> handed_to;
    std::map<RobotId, Tick> looked_for;  // robots it went looking for, with what it knew of them then
    std::map<int, Tick> shunned;         // tasks it left for want of work: it joins them again only after
    std::map<int, Tick> visited;         // seen tasks it went to: it goes there again only after
    int seen_progress = -1;              // the work on its task it last saw, and since when
    Tick idle_since = -1;
    Tick round_from = -1;  // when its current round of looking for lost robots began
  };

  void step(RobotId r, const std::vector<int>& fresh);  // the rule table, on r's own view
  void receive(const Message& m);

  // Transitions.
  void lead(RobotId r, int task, RobotId principal);
  void join(RobotId r, int task, CellId slot, RobotId leader);
  void start_planning(RobotId r);
  void take_over(RobotId r);
  void withdraw(RobotId r);
  void dissolve(RobotId r);
  void release(RobotId r);

  // A leader's upkeep of its group, and a finder's of its hand-overs.
  void tend_group(RobotId r);
  void tend_handovers(RobotId r);
  void tend_dismissed(RobotId r);
  void watch_work(RobotId r);
  Tick stall() const;  // ticks a group may stand idle on its site: one crossing of the map
  Tick retry() const;
  CellId seek(RobotId r);
  int seen_task(RobotId r) const;
  void ask(RobotId r, Post& post, RobotId o);
  RobotId candidate(RobotId r, const std::string& type, CellId near, bool free_only,
                    const std::map<RobotId, Tick>& declined) const;

  bool leads(RobotId r) const { return (*as_)[r].hired() && (*as_)[r].leader == r; }
  bool leader_gone(RobotId r) const;
  bool first_on_site(RobotId r) const;
  bool willing(RobotId r, int task) const;
  // Task a takes precedence over b: found earlier (or, ranked by urgency, judged to have less time).
  bool older(int a, int b) const;
  Tick patience(RobotId r, RobotId o) const;
  // The post `holder` holds in the group r leads for `task`; null when r leads no such group.
  Post* post_of(RobotId r, int task, RobotId holder);
  void send(Message::Kind kind, RobotId from, RobotId to, int task, CellId slot = kNoCell, bool lead = false,
            bool leads = false);

  TaskRank rank_;
  const TaskView* v_ = nullptr;
  std::vector<Assignment>* as_ = nullptr;
  std::vector<Roamer> roamers_;
  Patrol patrol_;
  std::vector<char> noticed_;  // per task: its finder has acted on it
  std::map<std::string, std::uint64_t> counts_;
};

}  // namespace hexswarm
