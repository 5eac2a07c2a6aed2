#pragma once
/// The C++ object behind uuvtrack.Controller and its classes (one per registered controller
/// type, control.cpp), and how the block files make one.

#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "python_controller.h"
#include "uuvtrack/control/controller_factory.h"
#include "uuvtrack/control/tracking_error.h"
#include "uuvtrack/model/vehicle_model.h"

namespace uuvtrack::python {

namespace py = pybind11;

/// A controller together with its own nominal model (the J, M and Theta it computes with),
/// the model that turns an Eq. 11 reference (eta_d, nu_d, tau_d) into eta_d and its
/// derivatives, and the control period it runs at, so that Python calls it with states (not
/// error systems) and the observer state stays inside.
class PyController {
 public:
  PyController(ControllerConfig config, std::shared_ptr<const VehicleModel> model, double period,
               std::shared_ptr<const VehicleModel> reference_model = nullptr)
      : config_(std::move(config)),
        model_(std::move(model)),
        reference_model_(reference_model ? std::move(reference_model) : model_),
        period_(period),
        controller_(make_controller(config_)) {}
  virtual ~PyController() = default;

  void reset() {
    controller_->reset();
    pending_ = false;
    has_error_ = false;
  }

  DofSet dofs() const { return model_->dofs(); }

  /// The reference sample of an Eq. 11 reference state (eta_d, nu_d) driven by tau_d.
  ReferenceSample model_reference(const Vec6& eta_d, const Vec6& nu_d, const Vec6& tau_d) const {
    return model_reference_sample(*reference_model_, eta_d, Attitude(eta_d), nu_d, tau_d);
  }

  Vec6 compute(double t, const Vec6& eta, const Vec6& nu, const ReferenceSample& reference) {
    if (pending_)
      throw std::logic_error(
          "compute() called twice without applied(): call applied(tau) after each compute() "
          "(or use step(), which does both)");
    error_ = PyTrackingError{tracking_error(*model_, t, eta, nu, reference), model_};
    tau_ = controller_->compute(error_.e);
    t_ = t;
    pending_ = has_error_ = true;
    return tau_;
  }

  void applied(const std::optional<Vec6>& tau) {
    if (!pending_) throw std::logic_error("applied() needs a compute() before it");
    controller_->applied(error_.e, tau ? *tau : tau_, period_);
    pending_ = false;
  }

  const ControllerConfig& config() const { return config_; }
  const std::shared_ptr<const VehicleModel>& model() const { return model_; }
  const std::shared_ptr<const VehicleModel>& reference_model() const { return reference_model_; }
  double period() const { return period_; }
  double time() const { return t_; }
  bool pending() const { return pending_; }
  const Vec6& s() const { return controller_->s(); }
  const Vec6* z1() const { return controller_->disturbance_estimate(); }
  std::optional<PyTrackingError> last_error() const {
    return has_error_ ? std::optional<PyTrackingError>(error_) : std::nullopt;
  }

 private:
  ControllerConfig config_;
  std::shared_ptr<const VehicleModel> model_;
  std::shared_ptr<const VehicleModel> reference_model_;
  double period_;
  std::unique_ptr<Controller> controller_;
  PyTrackingError error_;
  Vec6 tau_ = Vec6::Zero();
  double t_ = 0;
  bool pending_ = false;
  bool has_error_ = false;
};

/// A controller object of the Python class of config.type (FdoNtsmc for "fdo-ntsmc", ...), with
/// `config`'s gains, computing with `model` at `period` (s); an Eq. 11 reference drives
/// `reference_model` (null: `model`). Throws std::invalid_argument for an unknown type.
std::unique_ptr<PyController> make_py_controller(
    const ControllerConfig& config, std::shared_ptr<const VehicleModel> model, double period,
    std::shared_ptr<const VehicleModel> reference_model = nullptr);

/// A controller config of `type` with the registry's defaults, changed by `gains` (name ->
/// number or N numbers; None keeps the default), for a controller whose own model is `model`
/// (its DOF set gives N). Checked by the library as a scenario's controllers are: InputError
/// (a ValueError) naming `origin` and the key; ValueError for a name that is no gain of the type.
ControllerConfig config_from_gains(const std::string& type, const py::dict& gains,
                                   const std::string& origin, const VehicleParameters& model);

/// The gains of `c` by key, each an (N,) array on `dofs`, in the registry's order.
py::dict gains_dict(const ControllerConfig& c, DofSet dofs);

}  // namespace uuvtrack::python
