// The biped template places each finger on a straight line from the wrist marker to the
// fingertip marker, spread across the palm by a fixed share of the hand's length. A modelled
// hand's fingers are spread, slightly curled and of their own lengths: on the sample, each
// finger's skin is centred 1.0–3.1 cm off the bones placed for it, more than a finger is thick,
// so a curled finger bends about a point outside itself and its skin folds (issue 18). This
// moves each finger's joints onto the finger the mesh has: the skin nearest each finger's
// bones is taken as that finger, the line through it found (its principal axis), every joint
// of the finger moved onto that line, keeping its place along it, and the finger's end put at
// the tip of its skin; three rounds, each finding the fingers' skin again with the moved bones.
// A hand without separate fingers (too little skin nearest a finger's bones) keeps the template's.
// The thumb's first joint is then put where the thumb turns, at its carpometacarpal inside the
// thenar: the line through the thumb's skin would put it at the web, beside the
// index knuckle, and a thumb flexed there folds the palm (issue 18).
#pragma once

#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "runtime/body/skeleton.h"

namespace avatara::body {

// Which of a hand's chains (each a finger's joints from its first out; positions in `world`,
// indexed by joint) is the thumb: the one whose second joint lies farthest from the others'.
// The fingers' second joints lie in a row beyond the knuckles; the thumb's knuckle stands off
// toward the wrist and the palm. −1 for fewer than three chains, or a chain of fewer than three.
int findThumb(std::span<const std::vector<std::size_t>> chains, std::span<const glm::vec3> world);

// `hand`: the joint whose children start the fingers. Joints with rest rotations (not the
// template's identity) are left alone. Returns how many fingers it moved.
int fitFingersToMesh(Skeleton& skeleton, std::size_t hand, std::span<const glm::vec3> positions);

}  // namespace avatara::body
