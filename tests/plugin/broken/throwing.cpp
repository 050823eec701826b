// A correctly registered plugin whose only model throws from its constructor
// (after the base class has validated the parameters): the host must report
// the message, not crash.

#include <colibri/plugin/register_plugin.hpp>

#include <stdexcept>

namespace {

class ThrowingMotor final : public colibri::PropulsionModel {
 public:
  static const std::vector<colibri::PropulsionParamSpec>& Parameters() {
    static const std::vector<colibri::PropulsionParamSpec> p = {
        {"K", colibri::Dimension::kNone, false, 1.0, "unused"}};
    return p;
  }
  explicit ThrowingMotor(const colibri::PropulsionConfig& c)
      : PropulsionModel(c, "throwing_motor", Parameters(), colibri::DriveInertia{}) {
    throw std::runtime_error("throwing_motor refuses to be built (deliberately)");
  }
  template <typename T>
  void Residual(const colibri::EvalContext&, const colibri::LocalView<T>& in, T* r) const {
    r[0] = in.xdot(omega_);
  }
  template <typename T>
  void Outputs(const colibri::EvalContext&, const colibri::LocalView<T>&, T*) const {}

  COLIBRI_AUTODIFF_BLOCK()
};

COLIBRI_DEFINE_AUTODIFF_BLOCK(ThrowingMotor)

}  // namespace

COLIBRI_PLUGIN("broken_throwing", "0.0.1",
               COLIBRI_PLUGIN_MODEL(ThrowingMotor, "throwing_motor", "constructor always throws"))
