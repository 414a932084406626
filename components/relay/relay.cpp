#include "relay/relay.h"

#include <algorithm>

#include "common/param_error.h"
#include "model/known_delay.h"

namespace tether {

void RelayParams::validate() const {
  require(tau1 != nullptr, "tau1", "none", "needs a delay profile");
  require(tau2 != nullptr, "tau2", "none", "needs a delay profile");
  require(capacity >= 16, "capacity", capacity, "must be >= 16");
  for (std::size_t i = 0; i < faults.size(); ++i) {
    try {
      faults[i].validate();
    } catch (const ParamError& e) {
      throw ParamError("faults[" + std::to_string(i) + "]." + e.key(), e.what());
    }
  }
}

Relay::Relay(const RelayParams& params)
    : params_(params), faults_(params.faults, params.fault_seed) {
  params_.validate();
  for (auto& q : queue_) q.resize(params_.capacity);
  due_.resize(params_.capacity);
}

const model::DelayProfile& Relay::profile(RelayChannel ch) const {
  switch (ch) {
    case RelayChannel::kCommandToSlave:
    case RelayChannel::kCommandToMaster:
      return *params_.tau1;
    default:
      return *params_.tau2;
  }
}

double Relay::imposed(RelayChannel ch, double t) const {
  return profile(ch).value(t);
}

void Relay::hold(RelayChannel ch, Held h) {
  const std::size_t i = index(ch);
  h.egress = model::KnownDelay::arrival(profile(ch), h.ingress);
  h.seq = seq_[i]++;
  if (faults_.empty()) {
    push(i, h);
    return;
  }
  double copy_egress = h.egress;
  const int copies = faults_.apply(ch, h.ingress, h.egress, copy_egress);
  if (copies >= 1) push(i, h);
  if (copies == 2) {
    h.egress = copy_egress;
    push(i, h);
  }
}

void Relay::push(std::size_t i, const Held& h) {
  if (size_[i] == queue_[i].size()) {
    // Full: drop the oldest, which is the first to be late anyway.
    std::move(queue_[i].begin() + 1, queue_[i].begin() + static_cast<long>(size_[i]),
              queue_[i].begin());
    --size_[i];
    ++overflowed_;
  }
  queue_[i][size_[i]++] = h;
}

void Relay::send_command(const CommandSample& c, double now) {
  Held h;
  h.ingress = now;
  h.command = c;
  hold(RelayChannel::kCommandToSlave, h);
  hold(RelayChannel::kCommandToMaster, h);
}

void Relay::send_slave_state(const DeviceSample& s, double now) {
  Held h;
  h.ingress = now;
  h.state = s;
  hold(RelayChannel::kSlaveToController, h);
}

void Relay::send_master_state(const DeviceSample& s, double now) {
  Held h;
  h.ingress = now;
  h.state = s;
  hold(RelayChannel::kMasterToController, h);
}

std::size_t Relay::collect_due(RelayChannel ch, double now) {
  const std::size_t i = index(ch);
  auto& q = queue_[i];
  std::size_t n_due = 0;
  std::size_t kept = 0;
  for (std::size_t k = 0; k < size_[i]; ++k) {
    if (q[k].egress <= now) {
      due_[n_due++] = q[k];
    } else {
      q[kept++] = q[k];
    }
  }
  size_[i] = kept;
  // A profile with tau' >= 1 can make a later sample due first: deliver in arrival order.
  // Insertion sort: stable, allocation-free (std::stable_sort takes a buffer from the heap),
  // and linear on the already-ordered input a causal profile gives.
  for (std::size_t k = 1; k < n_due; ++k) {
    for (std::size_t j = k; j > 0 && due_[j].egress < due_[j - 1].egress; --j) {
      std::swap(due_[j], due_[j - 1]);
    }
  }
  for (std::size_t k = 0; k < n_due; ++k) {
    last_[i] = {due_[k].seq, ch, due_[k].ingress, due_[k].egress, due_[k].egress - due_[k].ingress};
  }
  forwarded_[i] += n_due;
  return n_due;
}

std::size_t Relay::release_commands(RelayChannel ch, double now, DeliveredCommand* out,
                                    std::size_t cap) {
  const std::size_t n = collect_due(ch, now);
  const std::size_t first = n > cap ? n - cap : 0;
  overflowed_ += first;
  for (std::size_t k = first; k < n; ++k) out[k - first] = {due_[k].command, due_[k].egress};
  return n - first;
}

bool Relay::release_state(RelayChannel ch, double now, DeviceSample& out) {
  const std::size_t n = collect_due(ch, now);
  if (n == 0) return false;
  out = due_[n - 1].state;
  return true;
}

}  // namespace tether
