// One joint's picture: its curves from trajectory.csv (or limb_error.csv) and its SVG.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "decimate.hpp"
#include "format.hpp"
#include "obc/plot.hpp"
#include "obc/result_columns.hpp"
#include "obc/speed_limit.hpp"

namespace obc::plot {

/// The four curves of a joint in trajectory.csv, in column order.
inline constexpr int kNumCurves = 4;
/// The curves drawn: trajectory.csv's J_human, J_composed, J_regulated and J_played (the
/// commands the robot plays), named as before J_played was written.
inline constexpr std::array<std::string_view, kNumCurves> kCurveNames = {"human", "composed", "regulated", "command"};

/// One joint's picture.
struct JointPlot {
    std::string joint;
    double min_rad = kNaN, max_rad = kNaN;              ///< NAO limits (NaN: none drawn)
    std::array<std::vector<Point>, kNumCurves> curves;  ///< [rad], time-column scale [s]
    std::array<bool, kNumCurves> present{};             ///< the curve had a column
    double t_min = kNaN, t_max = kNaN;                  ///< x range, time-column scale [s]
    std::vector<double> boundaries;                     ///< window bounds, time-column scale
    std::vector<std::pair<double, double>> empty;       ///< spans without data (empty windows)
    double gap_s = kNaN;  ///< a line breaks where samples are further apart than this
    bool decimated = false;
    std::int64_t samples = 0;
    std::array<std::string, kNumCurves> labels{};  ///< legend labels ("" : the trajectory's)
    std::string y_label;                            ///< "" : "angle [deg]"
};
/// The SVG text of a joint plot (no XML declaration, so it also embeds in HTML). The root
/// carries data-t-min, data-t-max, data-t-offset, data-y-min-deg and data-y-max-deg, and the
/// rect of class "plot-area" the pixel box they map to: x = area.x + (t - offset - t_min) /
/// (t_max - t_min) * area.width, y = area.y + (y_max - deg) / (y_max - y_min) * area.height.
std::string jointSvg(const JointPlot& plot, const PlotOptions& options);

/// Pixel columns of a joint plot's drawing area: the number of decimation buckets.
int plotAreaWidth(const PlotOptions& options);

/// The curves of trajectory.csv, one JointPlot per arm joint (curves, present, t range,
/// samples); `range` is the run's first and last time when known.
std::array<JointPlot, 8> readTrajectory(const std::string& path, int buckets,
                                        std::optional<std::pair<double, double>> range,
                                        std::vector<std::string>& notes);

/// limb_error.csv (written by obc fit --plots) as a plot of the frame's limb-direction error
/// of the floor, composed, regulated and command against time (values in the curves' radian
/// scale, drawn in degrees); no value when the file is absent.
std::optional<JointPlot> readLimbErrors(const std::string& path, int buckets,
                                        std::optional<std::pair<double, double>> range);

/// The same plot computed from trajectory.csv, for a result without limb_error.csv (obc plot
/// of a result fitted without --plots): the subject's directions are J_human's (equal to
/// the run's but where --ik-continuity eased them), the floor J_human clipped and speed
/// limited at `speed_limit`'s table speeds; with `safe` the curves are those of the safe
/// stage's limb_error.csv (floor, regulated, persample, command), otherwise the plain one's.
/// No value when trajectory.csv is absent or lacks the columns.
std::optional<JointPlot> limbErrorsFromTrajectory(const std::string& path, int buckets,
                                                  std::optional<std::pair<double, double>> range,
                                                  SpeedLimit speed_limit, bool safe);

}  // namespace obc::plot
