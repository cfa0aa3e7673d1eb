// The settings of a fit, their bounds and the presets. Defaults are the thesis' (docs/method.md §6-§8).
#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "obc/fit.hpp"
#include "obc/per_joint.hpp"
#include "obc/speed_limit.hpp"
#include "obc/frame.hpp"

namespace obc {

enum class GapPolicy { drop, hold, interpolate, error };
enum class TimeBase { absolute, window };
const char* gapPolicyName(GapPolicy g);
const char* timeBaseName(TimeBase t);

/// Every setting of a fit.
struct PipelineOptions {
    ReaderOptions reader;
    bool mirror = false;                          ///< robot as the subject's mirror image
    GapPolicy gaps = GapPolicy::interpolate;      ///< repair of frames without usable arm joints
    double window_s = 5.0;                        ///< window length T [s]
    TimeBase time_base = TimeBase::absolute;      ///< primitives at elapsed time, or since window start
    PrimitiveLibrary library;                     ///< R_i(t) = cos(w_i t)
    PerJoint kp = 0.15;                           ///< PI proportional gain, per joint
    PerJoint ki = 0.00001;                        ///< PI integral gain, per joint
    SpeedLimit speed_limit = SpeedLimit::noload;
    double speed_fraction = 1.0;                  ///< with `nominal`: this fraction of it
    double lead_in_s = 1.0;                       ///< commands.json: time to reach the first pose [s]
    double max_condition = 1e12;                  ///< beyond this cond(Psi) the solve is truncated
    // Fidelity settings (--preset fidelity); each off in the thesis preset.
    std::string preset = "thesis";                ///< the preset the settings started from
    double blend_s = 0.0;                         ///< fits widened by this on both sides, cross-faded [s]
    bool fit_clipped = false;                     ///< fit the angles clipped to the NAO limits
    bool limb_weighting = false;                  ///< weight each angle by how much it moves the limb
    bool ik_continuity = false;                   ///< continuous angles, eased near singular poses
    bool regulator = true;                        ///< the PI regulator (off: regulated = composed)
};

/// The bounds of the numeric options (documented in man/obc.1).
inline constexpr double kMinWindow_s = 0.1, kMaxWindow_s = 3600.0;
inline constexpr double kMinFrameStep_s = 0.001;  ///< closer frames are dropped; --rate <= 1 / this
inline constexpr double kMinRate_hz = 0.01, kMaxRate_hz = 1.0 / kMinFrameStep_s;
inline constexpr double kMinLeadIn_s = 0.02, kMaxLeadIn_s = 600.0;  ///< one ALMotion cycle .. 10 min
inline constexpr double kMaxFrequency_rad_s = 10000.0;
inline constexpr double kMaxConditionBound = 1e16;  ///< beyond it a double cannot tell
inline constexpr double kMaxElapsed_s = 1e9;        ///< a frame's time after the first one

/// A setting's value as the reports give it.
using SettingValue = std::variant<bool, long long, double, std::string, std::vector<double>>;

/// One setting: its option, --help's text, its bounds and how the reports name it. The table of
/// them (src/pipeline/options.cpp) is what the command line registers, validateOptions checks and
/// report.json, report.txt and report.html print; the fields and the defaults stay in the
/// option structs.
struct SettingSpec {
    const char* option = nullptr;       ///< "--window"; nullptr: a value only the reports give
    const char* placeholder = "";       ///< --help's name of the value
    std::string help;                   ///< --help's text; empty: registered by hand
    bool show_default = true;           ///< --help shows the default ("=5")
    const char* unit = "";              ///< after a number in the bound's message and the reports
    bool ranged = false;                ///< the number must lie in [lo, hi]
    double lo = 0.0, hi = 0.0;
    const char* bound_note = "";        ///< after the range in its message
    bool zero_ok = false;               ///< 0 stands for a default and is not checked
    double* (*number)(PipelineOptions&) = nullptr;    ///< the setting's number, if it is one
    PerJoint* (*joints)(PipelineOptions&) = nullptr;  ///< or its value per arm joint
    void (*check)(const PipelineOptions&) = nullptr;  ///< other checks, made before the range's
    const char* json_key = nullptr;     ///< its key in report.json's "settings"; nullptr: none
    SettingValue (*value)(const PipelineOptions&) = nullptr;  ///< its value there (else *number)
    const char* label = nullptr;        ///< report.html's label; nullptr: made from the key
    const char* text = nullptr;         ///< report.txt's name; nullptr: not in report.txt
};

/// Every setting of a fit, in report.json's order (the order of validateOptions' checks).
const std::vector<SettingSpec>& pipelineSettings();
/// The settings of the command stage's options (their fields are CommandOptions'; their bounds
/// are checked by validateCommandOptions).
const std::vector<SettingSpec>& commandSettings();
/// The setting of an option ("--window") or of a report.json key ("window_s"), from either
/// table; std::logic_error for an unknown one.
const SettingSpec& settingSpec(std::string_view option_or_key);
/// The value a setting has in `o`, as report.json holds it.
SettingValue settingValue(const SettingSpec& s, const PipelineOptions& o);
/// report.txt's words for a setting: "window 5 s", "mirror off", "PI kp 0.15".
std::string settingText(const SettingSpec& s, const PipelineOptions& o);
/// Throws Error(usage) when the setting's number, or one joint's, is out of its range; the
/// range check of validateOptions.
void checkRange(const SettingSpec& s, const PipelineOptions& o);

/// Throws Error(usage) naming the option, its value and the bound when one is out of range.
void validateOptions(const PipelineOptions& o);
/// The checks of the fidelity settings (blend, primitive library); part of validateOptions.
void validateFidelityOptions(const PipelineOptions& o);

/// The settings of a preset: "thesis" (the defaults above) or "fidelity"; Error(usage) for
/// another name.
PipelineOptions presetOptions(const std::string& name);
/// The primitive library of the fidelity preset.
inline constexpr const char* kFidelityPrimitives = "bspline:0.15:0.0001";

}  // namespace obc
