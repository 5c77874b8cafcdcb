#include "autonomy/supervisor_types.hpp"

namespace bi::autonomy {

std::string_view toString(State state) {
  switch (state) {
    case State::kAcquire: return "acquire";
    case State::kFollow: return "follow";
    case State::kPassColumn: return "pass_column";
    case State::kDescend: return "descend";
    case State::kHop: return "hop";
    case State::kLost: return "lost";
    case State::kStale: return "stale";
    case State::kBackAway: return "back_away";
    case State::kLand: return "land";
    case State::kFinished: return "finished";
    case State::kAborted: return "aborted";
  }
  return "unknown";
}

}  // namespace bi::autonomy
