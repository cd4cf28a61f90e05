#pragma once
// The state machine engine of every component (IGSTK's igstkStateMachine, without its
// macros): typed states and inputs, one declared transition table
// (state, input) -> (next state, action), invalid inputs rejected and reported, every
// transition logged, and the diagram exported from the running table (DOT, SCXML).
//
// A component's public requests become inputs; actions may push further inputs (the attempt
// pattern: an action tries to connect and pushes Succeeded or Failed). Inputs pushed while an
// action runs are queued and processed in order after it, so actions never nest.
// A machine is driven from one thread: the component's owner.
#include <deque>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/util/log.h"

namespace uscal {

template <typename State, typename Input>
class StateMachine {
 public:
  using Action = std::function<void()>;

  struct Transition {
    State from;
    Input input;
    State to;
    Action action;  // may be empty
  };

  // One record per processed input, accepted or rejected: enough to replay a session.
  struct LogEntry {
    State from;
    Input input;
    State to;
    bool accepted;
  };

  using TransitionObserver = std::function<void(State from, Input input, State to)>;
  using RejectionObserver = std::function<void(State state, Input input)>;

  // Every state and input that appears in the table must be named; the table must not give
  // two transitions for one (state, input). A malformed table is a programming error.
  StateMachine(std::string name, State initial, std::vector<std::pair<State, std::string>> states,
               std::vector<std::pair<Input, std::string>> inputs, std::vector<Transition> table)
      : name_(std::move(name)),
        state_(initial),
        initial_(initial),
        states_(std::move(states)),
        inputs_(std::move(inputs)),
        table_(std::move(table)) {
    for (const Transition& t : table_) {
      StateName(t.from);
      StateName(t.to);
      InputName(t.input);
      declared_.insert(static_cast<int>(t.input));
      if (!index_.emplace(Key(t.from, t.input), &t - table_.data()).second) {
        throw std::logic_error(name_ + ": two transitions for (" + StateName(t.from) + ", " +
                               InputName(t.input) + ")");
      }
    }
    StateName(initial);
  }

  StateMachine(const StateMachine&) = delete;
  StateMachine& operator=(const StateMachine&) = delete;

  // Pushes an input. Returns false when the current state has no transition for it (the
  // request is invalid now): nothing changes, the rejection is logged and observers told.
  // Inputs pushed from inside an action are queued; their acceptance is not returned.
  bool Process(Input input) {
    queue_.push_back(input);
    if (processing_) return true;
    processing_ = true;
    bool first_accepted = true;
    bool first = true;
    while (!queue_.empty()) {
      const Input next = queue_.front();
      queue_.pop_front();
      const bool accepted = Step(next);
      if (first) first_accepted = accepted;
      first = false;
    }
    processing_ = false;
    return first_accepted;
  }

  // True when `input` would be accepted now (for enabling buttons from the state).
  bool Accepts(Input input) const { return index_.count(Key(state_, input)) > 0; }
  // True when some state of the table accepts `input` (machines that share inputs: a
  // machine that does not declare an input has no say on it).
  bool Declares(Input input) const { return declared_.count(static_cast<int>(input)) > 0; }

  State state() const { return state_; }
  const std::string& name() const { return name_; }
  std::string StateName(State s) const { return Lookup(states_, s, "state"); }
  std::string InputName(Input i) const { return Lookup(inputs_, i, "input"); }
  const std::vector<Transition>& table() const { return table_; }
  const std::vector<LogEntry>& history() const { return history_; }

  void SetTransitionObserver(TransitionObserver observer) { on_transition_ = std::move(observer); }
  void SetRejectionObserver(RejectionObserver observer) { on_rejection_ = std::move(observer); }

  // Graphviz DOT of the table, states in declaration order, initial state marked.
  std::string ToDot() const {
    std::string dot = "digraph \"" + name_ + "\" {\n  rankdir=LR;\n  node [shape=box, style=rounded];\n";
    dot += "  __start [shape=point];\n  __start -> \"" + StateName(initial_) + "\";\n";
    for (const auto& [state, label] : states_) dot += "  \"" + label + "\";\n";
    for (const Transition& t : table_) {
      dot += "  \"" + StateName(t.from) + "\" -> \"" + StateName(t.to) + "\" [label=\"" +
             InputName(t.input) + "\"];\n";
    }
    return dot + "}\n";
  }

  // W3C SCXML of the same table (events are input names).
  std::string ToScxml() const {
    std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    xml += "<scxml xmlns=\"http://www.w3.org/2005/07/scxml\" version=\"1.0\" name=\"" + name_ +
           "\" initial=\"" + StateName(initial_) + "\">\n";
    for (const auto& [state, label] : states_) {
      xml += "  <state id=\"" + label + "\">\n";
      for (const Transition& t : table_) {
        if (t.from == state) {
          xml += "    <transition event=\"" + InputName(t.input) + "\" target=\"" +
                 StateName(t.to) + "\"/>\n";
        }
      }
      xml += "  </state>\n";
    }
    return xml + "</scxml>\n";
  }

 private:
  using KeyType = std::pair<int, int>;
  static KeyType Key(State s, Input i) { return {static_cast<int>(s), static_cast<int>(i)}; }

  template <typename T>
  std::string Lookup(const std::vector<std::pair<T, std::string>>& names, T value,
                     const char* what) const {
    for (const auto& [key, label] : names) {
      if (key == value) return label;
    }
    throw std::logic_error(name_ + ": unnamed " + what + " " + std::to_string(static_cast<int>(value)));
  }

  bool Step(Input input) {
    const auto it = index_.find(Key(state_, input));
    if (it == index_.end()) {
      history_.push_back({state_, input, state_, false});
      LogWarning(name_ + ": rejected input " + InputName(input) + " in state " + StateName(state_));
      if (on_rejection_) on_rejection_(state_, input);
      return false;
    }
    const Transition& t = table_[it->second];
    const State from = state_;
    state_ = t.to;
    history_.push_back({from, input, t.to, true});
    LogInfo(name_ + ": " + StateName(from) + " --" + InputName(input) + "--> " + StateName(t.to));
    if (on_transition_) on_transition_(from, input, t.to);
    if (t.action) t.action();
    return true;
  }

  std::string name_;
  State state_;
  State initial_;
  std::vector<std::pair<State, std::string>> states_;
  std::vector<std::pair<Input, std::string>> inputs_;
  std::vector<Transition> table_;
  std::map<KeyType, size_t> index_;
  std::set<int> declared_;
  std::vector<LogEntry> history_;
  std::deque<Input> queue_;
  bool processing_ = false;
  TransitionObserver on_transition_;
  RejectionObserver on_rejection_;
};

}  // namespace uscal
