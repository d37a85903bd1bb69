#include "graspkit/interfaces.hpp"

namespace graspkit {

// Out of line so that each interface has one vtable and typeinfo, in this library.
ContactSelector::~ContactSelector() = default;
ForceDistributor::~ForceDistributor() = default;
IndexEvaluator::~IndexEvaluator() = default;
IkSolver::~IkSolver() = default;

}  // namespace graspkit
