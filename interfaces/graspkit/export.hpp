#pragma once
// Symbol visibility. Everything is hidden by default (-fvisibility=hidden); the interfaces
// library exports its classes, a plugin exports exactly its entry point.
#define GRASPKIT_EXPORT __attribute__((visibility("default")))
