// environment/wall: unilateral walls (eq 5) -- the paper's at x = 0, an oblique one or a box --
// as a component.
#include "environment/environment.h"
#include "framework/registry.h"

namespace tether {
namespace {

class EnvironmentComponent final : public fw::Component {
 public:
  using Params = EnvironmentParams;
  EnvironmentComponent(const EnvironmentParams& p, fw::Setup& s)
      : env_(p, s.axes()),
        law_(s.output<EnvironmentSample>("law", "the walls' contact law (normals, k_e, b_e)")) {
    s.phase(0.75);  // like the operator: its law acts over the slave's next period
  }
  void initial_outputs() override { law_.write(env_.step(0.0)); }
  void step(const fw::Tick& tick) override { law_.write(env_.step(tick.t)); }

 private:
  Environment env_;
  fw::Out<EnvironmentSample>& law_;
};

}  // namespace

void EnvironmentParams::visit(fw::Visit& v) {
  v.field("stiffness", stiffness, "N/m", "wall stiffness k_e").required().non_negative();
  v.field("damping", damping, "N s/m", "wall damping b_e").required().non_negative();
  v.field("mass", mass, "kg", "environment mass: only 0 (a unilateral wall)");
  v.raw().group({"wall", "", "one wall, oblique to the axes (default: x = 0 on the first axis)"},
                [this](fw::ParamVisitor& inner) {
                  fw::Visit vi(inner);
                  vi.field("normal", wall_normal, 0, "",
                           "its normal, one entry per axis, pointing into the wall")
                      .required();
                  vi.field("offset", wall_offset, "m", "its surface: n . x = offset (n unit)");
                });
  v.raw().group({"box", "", "the slave inside a box: a wall on each face"},
                [this](fw::ParamVisitor& inner) {
                  fw::Visit vi(inner);
                  vi.field("min", box_min, 0, "m", "the lower face on each axis").required();
                  vi.field("max", box_max, 0, "m", "the upper face on each axis").required();
                });
}

TETHER_COMPONENT(EnvironmentComponent, "environment/wall",
                 "Unilateral walls with stiffness and damping: at x = 0, oblique, or a box");

}  // namespace tether
