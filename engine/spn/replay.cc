// Replay of recorded input: only the records that came from outside the net are applied; every
// other record is an effect that the fresh runtime reproduces by itself.
#include "engine/spn/replay.h"

#include <stdexcept>

namespace flotilla::spn {

void replay(const std::vector<Record>& records, Runtime& fresh) {
  fresh.set_replaying(true);
  for (const Record& r : records) {
    switch (r.kind) {
      case RecordKind::kProxyJoined:
        if (fresh.now_s() < r.time_s) fresh.advance_to(r.time_s);
        fresh.add_proxy(r.text);
        break;
      case RecordKind::kPlanStarted:
        if (fresh.now_s() < r.time_s) fresh.advance_to(r.time_s);
        fresh.start();
        break;
      case RecordKind::kReceived:
        fresh.replay_event(r);
        break;
      case RecordKind::kCommand:
        if (fresh.now_s() < r.time_s) fresh.advance_to(r.time_s);
        if (r.text == "abort")
          fresh.abort(r.instance);
        else if (r.text == "complete")
          fresh.complete(r.instance);
        else if (r.text == "soft_restart")
          fresh.soft_restart(r.instance);
        else if (r.text == "hard_restart")
          fresh.hard_restart(r.instance);
        break;
      default:
        break;
    }
  }
  fresh.set_replaying(false);
}

}  // namespace flotilla::spn
