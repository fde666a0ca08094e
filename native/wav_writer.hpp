#pragma once
#include <string>
#include <vector>

namespace splinelab::native {
// Writes interleaved stereo samples in [-1, 1] as a 16-bit PCM WAV file
// (RIFF, little-endian): the audio trace for listening to it outside the app.
bool write_stereo_wav(const std::string& path, const std::vector<float>& stereo, int sample_rate);
}  // namespace splinelab::native
