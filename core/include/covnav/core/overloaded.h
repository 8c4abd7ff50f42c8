#pragma once

namespace covnav::core {

/// The visitor of std::visit built from lambdas, one per alternative:
///   std::visit(Overloaded{[](const CircleObstacle& c) {...}, [](const PolygonObstacle& p) {...}},
///   v);
template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace covnav::core
