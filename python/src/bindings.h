#pragma once
/// The extension uuvtrack._uuvtrack in parts, one per block of the library
/// (include/uuvtrack/<block>/): bind_<block> adds to the module the classes and functions of
/// that block. module.cpp calls them in the blocks' order, so that a class is registered
/// before a signature that names it is written. The blocks actuation, environment and sensing
/// have no Python API yet, so no part.

#include <pybind11/pybind11.h>

namespace uuvtrack::python {

void bind_core(pybind11::module_& m);        ///< core.cpp: InputError, version(), git_commit()
void bind_model(pybind11::module_& m);       ///< model.cpp: VehicleModel and the gnc submodule
void bind_reference(pybind11::module_& m);   ///< reference.cpp: Trajectory
void bind_control(pybind11::module_& m);     ///< control.cpp: the error system, FDO, controllers
void bind_simulation(pybind11::module_& m);  ///< simulation.cpp: Scenario, RunData
void bind_io(pybind11::module_& m);          ///< io.cpp: output folders, metrics.json, files
void bind_paper(pybind11::module_& m);       ///< paper.cpp: built-in files, the paper's tables
void bind_study(pybind11::module_& m);       ///< study.cpp: run_study(), tune()

}  // namespace uuvtrack::python
