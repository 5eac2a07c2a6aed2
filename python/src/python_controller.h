#pragma once
/// Controllers written in Python, for uuvtrack.run() and uuvtrack.study(): the error a Python
/// controller is given (PyTrackingError, bound as uuvtrack.TrackingError) and the adapter that
/// makes an object with compute(error) -> tau a uuvtrack::Controller.

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "arrays.h"
#include "uuvtrack/control/controller.h"
#include "uuvtrack/control/tracking_error.h"
#include "uuvtrack/model/vehicle_model.h"

namespace uuvtrack::python {

namespace py = pybind11;

/// A TrackingError with the model it points to kept alive: the library's TrackingError holds
/// a plain pointer to its model, and Python may drop the VehicleModel first.
struct PyTrackingError {
  TrackingError e;
  std::shared_ptr<const VehicleModel> model;
  DofSet dofs() const { return e.dofs; }
};

/// A controller written in Python: any object with compute(error) -> tau, where error is a
/// uuvtrack.TrackingError (of the controller's model: the scenario's vehicle) and tau N numbers
/// (N, N m), and optionally reset() (called once before the run) and applied(error, tau, dt)
/// (the force actually applied, after the actuator limits, and the control period in s). Each
/// call takes the GIL; an exception it raises ends the run and propagates to the caller.
class PythonObjectController final : public Controller {
 public:
  PythonObjectController(py::object object, std::string name,
                         std::shared_ptr<const VehicleModel> model)
      : object_(std::move(object)), name_(std::move(name)), model_(std::move(model)) {}
  ~PythonObjectController() override {
    py::gil_scoped_acquire gil;
    object_ = py::object();
  }

  void reset() override {
    py::gil_scoped_acquire gil;
    if (py::hasattr(object_, "reset")) object_.attr("reset")();
  }

  Vec6 compute(const TrackingError& error) override {
    py::gil_scoped_acquire gil;
    const py::object tau = object_.attr("compute")(wrap(error));
    return dof_arg(tau, "controller '" + name_ + "': compute(error)'s result", model_->dofs());
  }

  void applied(const TrackingError& error, const Vec6& tau, double dt) override {
    py::gil_scoped_acquire gil;
    if (py::hasattr(object_, "applied"))
      object_.attr("applied")(wrap(error), to_array(tau, model_->dofs()), dt);
  }

 private:
  /// The error as Python sees it, pointing to a model that outlives the run.
  PyTrackingError wrap(const TrackingError& error) const {
    PyTrackingError e{error, model_};
    e.e.model = model_.get();
    return e;
  }

  py::object object_;
  std::string name_;
  std::shared_ptr<const VehicleModel> model_;
};

/// Checks that `object` can be a controller: it has a callable compute.
inline void require_python_controller(const std::string& name, const py::object& object) {
  if (!py::hasattr(object, "compute") || !PyCallable_Check(object.attr("compute").ptr()))
    throw py::type_error("controllers['" + name + "']: expected an object with compute(error) -> " +
                         "tau (and optionally reset() and applied(error, tau, dt)), got " +
                         type_name(object));
}

}  // namespace uuvtrack::python
