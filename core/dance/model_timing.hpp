#pragma once
// How a model keeps time, from its header: the beat clock's settings and, for a tempo-warped
// model, the warp (tempo_warp.hpp), or for a tempo-locked one the lock (tempo_lock.hpp). They
// live in the provenance entry; a model without them uses the clock's defaults and dances in
// seconds, as the models before them did.
#include "dance/beat_clock.hpp"
#include "dance/tempo_lock.hpp"
#include "dance/tempo_warp.hpp"
#include "model/model_file.hpp"

#include <optional>

namespace groovenet::dance {

BeatClockSettings beat_clock_settings_for(const ModelFile& file);
void store_beat_clock_settings(const BeatClockSettings& settings, ModelFile& file);

std::optional<TempoWarpSettings> tempo_warp_for(const ModelFile& file);
void store_tempo_warp(const TempoWarpSettings& settings, ModelFile& file);

std::optional<TempoLockSettings> tempo_lock_for(const ModelFile& file);
// nullopt removes the entry: the model dances unlocked.
void store_tempo_lock(const std::optional<TempoLockSettings>& settings, ModelFile& file);

}  // namespace groovenet::dance
