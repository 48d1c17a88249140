#include "scenegen/world/world.h"

#include "core/error.h"

namespace lineseg::scenegen {

const char* ObjectClassName(ObjectClass c) {
  switch (c) {
    case ObjectClass::kFloor: return "floor";
    case ObjectClass::kCeiling: return "ceiling";
    case ObjectClass::kWall: return "wall";
    case ObjectClass::kDoor: return "door";
    case ObjectClass::kOther: return "other";
  }
  return "other";
}

ObjectClass ObjectClassFromName(const std::string& name, const std::string& where) {
  for (ObjectClass c : {ObjectClass::kFloor, ObjectClass::kCeiling, ObjectClass::kWall,
                        ObjectClass::kDoor, ObjectClass::kOther}) {
    if (name == ObjectClassName(c)) return c;
  }
  throw Error(where + ": unknown object class '" + name +
              "' (expected floor, ceiling, wall, door or other)");
}

}  // namespace lineseg::scenegen
