// The catalogue of typical mistakes in students' lighting shaders (docs/mistakes.md): one row
// per mistake, with its machine-readable name (used in JSON), the feedback phrase a student
// reads, and how the reference is made to commit it: a change to the Scene, a deliberate
// departure of the reference's own computation (reference_impl/deliberate_mistakes.h), or
// rendering per vertex instead of per fragment.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "reference_impl/deliberate_mistakes.h"
#include "scene/scene.h"

namespace glc {

struct Mistake {
  std::string_view name{};  // e.g. "reflection_specular"
  // Completes "your image matches the reference with ...": what the shader does wrong.
  std::string_view feedback{};
  void (*change_scene)(Scene&) = nullptr;  // nullptr: the scene as the case gives it
  DeliberateMistakes reference{};          // what the reference computes differently
  bool per_vertex = false;                 // lit per vertex (Gouraud) instead of per fragment
};

// Every mistake, in the order a diagnosis lists ties.
std::span<const Mistake> mistake_catalogue();

// nullptr when no mistake has that name.
const Mistake* find_mistake(std::string_view name);

// The case's scene with the mistake's change applied (the scene itself when it has none).
Scene scene_with_mistake(const Scene& scene, const Mistake& mistake);

// The reference variant that renders the mistake when `expected_backend` renders the correct
// image: the per-vertex variant of a Phong one for per_vertex_lighting, else the same.
std::string backend_with_mistake(const std::string& expected_backend, const Mistake& mistake);

}  // namespace glc
