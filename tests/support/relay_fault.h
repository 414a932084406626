// Test support: a relay fault of a kind over [at_s, at_s + duration_s], on every channel, the
// rest of its fields at their defaults for the test to set.
#pragma once

#include "framework/faults.h"

namespace tether::test {

inline fw::RelayFault fault(fw::FaultKind kind, double at_s, double duration_s) {
  fw::RelayFault f;
  f.kind = kind;
  f.at_s = at_s;
  f.duration_s = duration_s;
  return f;
}

}  // namespace tether::test
