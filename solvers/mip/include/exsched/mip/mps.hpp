#pragma once
// Writes a MipModel in free MPS format, so that any outside solver can be run
// on exactly the model our backends solve (`exsched solve ... --write-model`).
//   - The objective row is `obj`, always minimised; a maximisation model
//     (objective_scale = -1) says so in a comment line.
//   - Ranged rows are G rows with a RANGES entry; free rows are N rows.
//   - Integer columns sit between MARKER INTORG / INTEND lines and always get
//     explicit bounds (readers disagree on the defaults of integer columns).
//   - A nonzero objective offset c0 is the RHS of `obj` written as -c0 (the
//     convention of GLPK and CPLEX).
#include <iosfwd>
#include <string>

#include "exsched/mip/mip_model.hpp"

namespace exsched::mip {

void write_mps(const MipModel& model, std::ostream& out);
std::string to_mps(const MipModel& model);

}  // namespace exsched::mip
