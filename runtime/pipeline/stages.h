// The built-in stages of the pipeline, in order:
//   parse      the XML-tagged script → <performance> of utterances, words and behaviours tied
//              to words; or BML 1.0 (bml_reader.h) → utterances and behaviours with their
//              timing constraints as written
//   recommend  behaviour rules (per-language XML) attach gestures, nods, shakes and brow raises
//              to words the script left untagged (BEAT-style)
//   tts        SSML with a mark before every word → audio, word and phoneme timings (a
//              recording named by the script instead, through StageContext::recordings)
//   lipsync    phonemes → visemes (dropping what is too short to be seen)
//   compile    BML's constraints solved (bml_realiser.h), then → the typed schedule (schedule.h;
//              as XML, the control protocol of
//              docs/control-protocol.md): visemes, expressions with approach/peak/relax,
//              gestures with their strokes on words, head and gaze
#pragma once

#include "runtime/pipeline/pipeline.h"

namespace avatara::pipeline {

Result<std::unique_ptr<PipelineStage>> makeParseStage(const StageContext& context, const pugi::xml_node& config);
Result<std::unique_ptr<PipelineStage>> makeRecommendStage(const StageContext& context, const pugi::xml_node& config);
Result<std::unique_ptr<PipelineStage>> makeTtsStage(const StageContext& context, const pugi::xml_node& config);
Result<std::unique_ptr<PipelineStage>> makeLipSyncStage(const StageContext& context, const pugi::xml_node& config);
Result<std::unique_ptr<PipelineStage>> makeCompileStage(const StageContext& context, const pugi::xml_node& config);

// A job for a script file's text, or for plain text in one language.
Job scriptJob(std::string scriptText, std::string source);
Job textJob(const std::string& text, const std::string& language);

}  // namespace avatara::pipeline
