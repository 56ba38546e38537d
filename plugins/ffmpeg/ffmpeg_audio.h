// Recorded speech in through the ffmpeg program: any file it reads (WAV, FLAC, MP3, OGG, the
// sound track of a video), any sample rate and channel count, decoded to mono 16-bit samples
// at the rate asked for, through a pipe.
#pragma once

#include <filesystem>

#include "runtime/core/result.h"
#include "runtime/speech/tts_engine.h"

namespace avatara::plugins {

// At most limits::kMaxPerformanceSeconds of sound; a longer file, one ffmpeg cannot read, or
// one with no audio stream is an error naming the file and what ffmpeg said.
Result<speech::Speech> decodeAudio(const std::filesystem::path& file, int sampleRate = 16000);

}  // namespace avatara::plugins
