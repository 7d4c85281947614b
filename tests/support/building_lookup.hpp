#pragma once
// The office tests' names for the default building (Section 6.1): the
// building itself, and its sites, doors and hallways looked up by name (a
// name that does not exist fails the test).
#include <gtest/gtest.h>

#include <string>

#include "exsched/problem/office/building.hpp"

namespace exsched::testing {

inline const office::Building& B() { return office::default_building(); }

inline SiteId site_named(const std::string& n) {
  for (std::size_t i = 0; i < B().sites().size(); ++i)
    if (B().sites()[i].name == n) return site_id(i);
  ADD_FAILURE() << "no site " << n;
  return SiteId{};
}

inline office::DoorId door_named(const std::string& n) {
  for (std::size_t i = 0; i < B().doors().size(); ++i)
    if (B().doors()[i].name == n) return office::door_id(i);
  ADD_FAILURE() << "no door " << n;
  return office::DoorId{};
}

inline office::HallwayId hallway_named(const std::string& n) {
  for (std::size_t i = 0; i < B().hallways().size(); ++i)
    if (B().hallways()[i].name == n) return office::hallway_id(i);
  ADD_FAILURE() << "no hallway " << n;
  return office::HallwayId{};
}

}  // namespace exsched::testing
