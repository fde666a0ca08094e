// Hear the curve (after Desmos's audio trace): t runs from the start of the
// curve to its end in a few seconds, the height y is the pitch and x the
// stereo position, and each joint is marked: a tick where the curve stays
// smooth (G2), a different blip where the curvature jumps (G1 only), a low
// buzz at a corner or a gap (no G1). One description here; web (Web Audio)
// and native (SDL audio) only play the rendered samples.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "math/piecewise_curve.hpp"

namespace splinelab::ui {

struct AudioTraceOptions {
    double seconds = 3.0;
    double low_hz = 220.0, high_hz = 880.0;  // the lowest and highest y: two octaves
    std::size_t steps = 400;                  // samples of the curve along t
};

enum class AudioMark { tick, curvature_jump, corner };

struct AudioTraceEvent {
    double time;  // seconds from the start
    AudioMark mark;
};

struct AudioTrace {
    double seconds = 0.0;
    // Per curve sample, evenly spaced in t (and so in time).
    std::vector<double> times, pitch_hz, pan;  // pan: -1 left .. +1 right
    std::vector<AudioTraceEvent> events;       // one per joint, in time order
};

// Pitch is exponential in y (equal steps of height sound like equal
// intervals), pan linear in x, both over the curve's own bounding box.
AudioTrace make_audio_trace(const PiecewiseCurve<glm::dvec2>& curve, const AudioTraceOptions& options = {});

// The trace as interleaved stereo samples (L, R, ...) in [-1, 1].
std::vector<float> render_audio_trace(const AudioTrace& trace, int sample_rate);

// What a joint sounds like, from its measured continuity.
AudioMark audio_mark(const ContinuityReport& joint);

}  // namespace splinelab::ui
