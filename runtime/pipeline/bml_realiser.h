// The compile stage's half of BML: once the voice has timed every word, each block's timing
// constraints are solved (bml_timing.h), blocks are composed (merge at the start, append after
// all before, appendAfter named blocks, replace and ASAP's interrupt cutting what they stop),
// every speech is moved to where its constraints put it — words, visemes, phonemes and its
// audio — and the behaviours become the schedule's commands at their solved times.
#pragma once

#include "runtime/core/result.h"

namespace avatara::pipeline {

struct Job;
struct Schedule;

// For a performance the BML reader wrote (<performance timing="bml">): fills `schedule`'s
// expressions, gestures, head movements and gaze, and moves the tree's utterances and
// `job.audio` in time. Word and viseme commands are left to the compile stage, which reads the
// moved tree. An error names the constraints that conflict.
Status realiseBml(Job& job, Schedule& schedule);

}  // namespace avatara::pipeline
