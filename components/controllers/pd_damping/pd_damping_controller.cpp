// controller/pd-damping: a local P+damping controller (pd_damping_law.h), one instance beside
// each device. It reads its own device directly and the other device through the network,
// and writes only its own device's field of the command.
#include "common/samples.h"
#include "framework/registry.h"
#include "pd_damping_law.h"
#include "pd_damping_params.h"

namespace tether::controllers {

class PdDampingController final : public fw::Component {
 public:
  using Params = PdDampingParams;
  PdDampingController(const Params& p, fw::Setup& s)
      : master_side_(p.is_master()),
        gains_{p.stiffness, p.damping(), p.max_force_n},
        local_(s.input<DeviceSample>("local", fw::InputPolicy::measurement(),
                                     "this side's device, directly")),
        remote_(s.input<DeviceSample>("remote", fw::InputPolicy::measurement(),
                                      "the other side's device, as the network delivers it")),
        command_(s.output<CommandSample>("command", "this side's force, numbered by the tick")) {
    s.single_axis_only();  // one axis: its law is written for one
    s.phase(0.5);          // after this side's device sampled (phase 0), read within the tick
    s.signal("force", "N", "the command to this side's device", &out_.force,
             fw::SignalFormat::kReal, fw::SignalLimit::kCommand);
    s.signal("error", "m", "own position minus the other's delayed position", &out_.error);
    s.signal("damping", "N s/m", "B, from the stability condition", &gains_.b);
  }

  void step(const fw::Tick& tick) override {
    const DeviceSample* own = local_.newest();
    const DeviceSample* other = remote_.newest();
    // Safe mode, or the other side not heard from yet: no force (a slave in safe mode holds
    // itself; a master renders nothing).
    out_ = (own && other && !tick.safe) ? pd_damping(gains_, own->x[0], own->v[0], other->x[0])
                                        : PdDampingForce{};
    // Numbered by the tick and stamped with its time, as the devices expect of a controller.
    CommandSample c;
    c.seq = static_cast<std::uint64_t>(tick.k);
    c.sent_at = tick.t;
    (master_side_ ? c.f_cm : c.f_cs)[0] = out_.force;
    command_.write(c);
  }

 private:
  bool master_side_;
  PdDampingGains gains_;
  fw::In<DeviceSample>& local_;
  fw::In<DeviceSample>& remote_;
  fw::Out<CommandSample>& command_;
  PdDampingForce out_;
};

TETHER_COMPONENT(PdDampingController, "controller/pd-damping",
                 "P+damping at each side for variable delay (Nuno et al.), B from the delay bound");

}  // namespace tether::controllers
