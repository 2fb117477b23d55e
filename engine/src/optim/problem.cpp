#include "lgp/optim/problem.hpp"

#include <stdexcept>

namespace lgp::optim {

std::string_view termTypeName(TermType type) {
  switch (type) {
    case TermType::kF:
      return "f";
    case TermType::kSos:
      return "sos";
    case TermType::kEq:
      return "eq";
    case TermType::kIneq:
      return "ineq";
  }
  return "?";
}

// The defaults are programmer errors: a problem must override the variant it declares.
void Problem::evaluate(const VecX&, VecX&, MatX*) {
  throw std::logic_error("optim::Problem::evaluate not implemented (dense jacobianFormat)");
}

void Problem::evaluateSparse(const VecX&, VecX&, SparseJacobian*) {
  throw std::logic_error("optim::Problem::evaluateSparse not implemented (sparse jacobianFormat)");
}

void Problem::termHessian(const VecX&, const VecX&, MatX&) {
  throw std::logic_error("optim::Problem::termHessian not implemented but hasTermHessian()");
}

void Problem::termHessianSparse(const VecX&, const VecX&, SparseHessian&) {
  throw std::logic_error("optim::Problem::termHessianSparse not implemented but hasTermHessian()");
}

}  // namespace lgp::optim
