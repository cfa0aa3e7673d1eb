#include "obc/limb_metric.hpp"

#include <algorithm>
#include <cmath>

#include "obc/body_model.hpp"
#include "obc/limb_error.hpp"
#include "obc/numbers.hpp"
#include "obc/output.hpp"
#include "obc/played_frames.hpp"
#include "obc/result_columns.hpp"

namespace obc {

void DegreeHistogram::add(double deg) {
    const double d = std::isfinite(deg) ? std::clamp(deg, 0.0, 180.0) : 180.0;
    // bin b holds ((b - 1) * 0.01, b * 0.01]; bin 0 holds exactly 0
    const auto b = static_cast<std::size_t>(std::min<double>(kBins, std::ceil(d / kBinDeg - 1e-9)));
    ++counts_[b];
    ++n_;
    sum_ += d;
}

double DegreeHistogram::quantile(double q) const {
    if (n_ == 0) return 0.0;
    const double need = q * static_cast<double>(n_);
    long long seen = 0;
    for (std::size_t b = 0; b < counts_.size(); ++b) {
        seen += counts_[b];
        if (static_cast<double>(seen) >= need - 1e-9) return static_cast<double>(b) / 100.0;  // b * kBinDeg
    }
    return 180.0;
}

LimbErrorSink::LimbErrorSink(SpeedLimit speed_limit, OutputFile* series, PlayedFrames* played)
    : floor_limiter_(maxSpeeds(speed_limit)), series_(series), played_(series ? played : nullptr) {
    if (series_) series_->buf() += played_ ? columns::limbErrorHeaderSafe() : columns::limbErrorHeader();
}

void LimbErrorSink::onWindow(const WindowResult&, const std::vector<SampleOut>& samples) {
    for (const SampleOut& s : samples) {
        const JointVector floor = floor_limiter_.step(s.t_s, clipToLimits(s.subject));
        const JointVector* stage[4] = {&floor, &s.composed, &s.regulated, &s.command};
        std::string& row = played_ ? row_ : series_ ? series_->buf() : row_;
        if (played_) row.clear();
        if (series_) appendNumber(row, s.time_s);
        // The subject's directions once; a stage equal to the subject has no error, one equal
        // to the stage before it the same (the results are those of limbDirectionErrors).
        const std::array<Vec3, 4> subject = naoLimbDirections(s.subject);
        LimbErrors e{};
        for (std::size_t k = 0; k < 4; ++k) {
            const JointVector& q = *stage[k];
            if (q == s.subject)
                e = LimbErrors{};
            else if (k == 0 || q != *stage[k - 1])
                e = limbErrorsBetween(subject, naoLimbDirections(q));
            for (std::size_t l = 0; l < 4; ++l) hist_[k][l].add(e.deg[l]);
            const double frame = e.meanDeg();
            hist_[k][4].add(frame);
            if (series_) {
                row += ',';
                appendNumber(row, frame);
            }
        }
        if (played_) {
            played_->limbRow(row);  // it adds command_deg, the keys' at the frame's time
        } else if (series_) {
            row += '\n';
            series_->maybeFlush();
        }
    }
}

LimbErrorSummary LimbErrorSink::summary() const {
    LimbErrorSummary s;
    s.samples = hist_[0][0].count();
    for (std::size_t k = 0; k < 4; ++k)
        for (std::size_t l = 0; l < 5; ++l) {
            s.mean_deg[k][l] = hist_[k][l].mean();
            s.p95_deg[k][l] = hist_[k][l].quantile(0.95);
        }
    return s;
}

}  // namespace obc
