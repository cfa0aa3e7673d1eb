// The keys at each frame's key time: trajectory.csv's J_played, limb_error.csv's command_deg
// and the report's command rows of the safe stage.
#include "obc/played_frames.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "obc/body_model.hpp"
#include "obc/error.hpp"
#include "obc/limb_error.hpp"
#include "obc/limits.hpp"
#include "obc/numbers.hpp"
#include "obc/writers.hpp"

namespace obc {

PlayedFrames::PlayedFrames(OutputFile* trajectory, OutputFile* limb_series, bool live)
    : traj_(trajectory), limb_series_(limb_series), live_(live) {}

PlayedFrames::~PlayedFrames() {
    if (spool_) std::fclose(spool_);
}

namespace {
/// More waiting frames than this (about 6 MB) go to the temporary file.
constexpr std::size_t kMaxHeldFrames = 8192;
constexpr std::size_t kRefillFrames = 1024;
constexpr int kFrameDoubles = 3 * kNumArmJoints;

[[noreturn]] void spoolFailed(const char* what) {
    throw Error(ExitCode::io, std::string("cannot ") + what + " a temporary file of the frames waiting for their keys: " +
                                  std::strerror(errno));
}
}  // namespace

void PlayedFrames::window(const WindowText* text, const std::vector<SampleOut>& samples) {
    // The frames before this window's all have their limb rows now: they may be spilled.
    if (tail_.size() >= kMaxHeldFrames && (!limb_series_ || limb_rows_ == tail_.size())) spill();
    std::string_view rows = text ? text->trajectoryRows() : std::string_view();
    for (const SampleOut& s : samples) {
        Frame f;
        if (!rows.empty()) {
            const std::size_t nl = rows.find('\n');
            f.row.assign(rows.substr(0, nl));
            rows.remove_prefix(nl == std::string_view::npos ? rows.size() : nl + 1);
        }
        f.human = s.human;
        f.subject = s.subject;
        f.target = clipToLimits(s.regulated);
        tail_.push_back(std::move(f));
    }
}

void PlayedFrames::limbRow(std::string_view row) {
    if (limb_rows_ >= tail_.size())
        throw Error(ExitCode::software, "a limb_error.csv row without its frame");
    tail_[limb_rows_++].limb.assign(row);
}

void PlayedFrames::spill() {
    if (!spool_ && !(spool_ = std::tmpfile())) spoolFailed("create");
    if (std::fseek(spool_, write_at_, SEEK_SET) != 0) spoolFailed("write");
    for (const Frame& f : tail_) {
        const std::uint32_t n[2] = {static_cast<std::uint32_t>(f.row.size()), static_cast<std::uint32_t>(f.limb.size())};
        double q[kFrameDoubles];
        for (int j = 0; j < kNumArmJoints; ++j) {
            q[j] = f.human(j);
            q[kNumArmJoints + j] = f.subject(j);
            q[2 * kNumArmJoints + j] = f.target(j);
        }
        if (std::fwrite(n, sizeof n, 1, spool_) != 1 || std::fwrite(f.row.data(), 1, n[0], spool_) != n[0] ||
            std::fwrite(f.limb.data(), 1, n[1], spool_) != n[1] || std::fwrite(q, sizeof q, 1, spool_) != 1)
            spoolFailed("write");
    }
    write_at_ = std::ftell(spool_);
    spooled_ += static_cast<long long>(tail_.size());
    tail_.clear();
    limb_rows_ = 0;
}

void PlayedFrames::refill() {
    if (std::fseek(spool_, read_at_, SEEK_SET) != 0) spoolFailed("read back");
    for (std::size_t i = 0; i < kRefillFrames && spooled_ > 0; ++i, --spooled_) {
        Frame f;
        std::uint32_t n[2];
        double q[kFrameDoubles];
        if (std::fread(n, sizeof n, 1, spool_) != 1) spoolFailed("read back");
        f.row.resize(n[0]);
        f.limb.resize(n[1]);
        if (std::fread(f.row.data(), 1, n[0], spool_) != n[0] || std::fread(f.limb.data(), 1, n[1], spool_) != n[1] ||
            std::fread(q, sizeof q, 1, spool_) != 1)
            spoolFailed("read back");
        for (int j = 0; j < kNumArmJoints; ++j) {
            f.human(j) = q[j];
            f.subject(j) = q[kNumArmJoints + j];
            f.target(j) = q[2 * kNumArmJoints + j];
        }
        head_.push_back(std::move(f));
    }
    read_at_ = std::ftell(spool_);
}

PlayedFrames::Frame* PlayedFrames::oldest() {
    if (head_.empty() && spooled_ > 0) refill();
    if (!head_.empty()) return &head_.front();
    if (!tail_.empty() && (!limb_series_ || limb_rows_ > 0)) return &tail_.front();
    return nullptr;
}

void PlayedFrames::popOldest() {
    if (!head_.empty()) {
        head_.pop_front();
        return;
    }
    tail_.pop_front();
    if (limb_series_) --limb_rows_;
}

void PlayedFrames::sampleAt(double key_time_s) {
    key_times_.push_back(key_time_s);
    resolve();
}

void PlayedFrames::command(double time_s, const JointVector& q) {
    if (have_b_) {
        ta_ = tb_;
        qa_ = qb_;
        have_a_ = true;
    }
    tb_ = time_s;
    qb_ = q;
    have_b_ = true;
    resolve();
}

void PlayedFrames::resolve() {
    bool wrote = false;
    // A frame is complete when a key at or after its time exists, and its limb row is there.
    while (!key_times_.empty() && have_b_ && key_times_.front() <= tb_) {
        Frame* f = oldest();
        if (!f) break;
        const double tau = key_times_.front();
        JointVector q = qb_;
        if (have_a_ && tb_ > ta_) q = qa_ + (qb_ - qa_) * ((tau - ta_) / (tb_ - ta_));
        complete(*f, q);
        popOldest();
        key_times_.pop_front();
        wrote = true;
    }
    if (wrote && live_) {
        if (traj_) traj_->flush();
        if (limb_series_) limb_series_->flush();
    }
}

void PlayedFrames::complete(Frame& f, const JointVector& q) {
    if (!q.allFinite()) nonFiniteResult("a played command", q.sum());
    if (traj_) {
        std::string& b = traj_->buf();
        b += f.row;
        for (int j = 0; j < kNumArmJoints; ++j) {
            b += ',';
            appendNumber(b, q(j));
        }
        b += '\n';
        if (!live_) traj_->maybeFlush();
    }
    for (int j = 0; j < kNumArmJoints; ++j) {
        const auto ju = static_cast<std::size_t>(j);
        const double e = q(j) - f.human(j);
        sumsq_[ju] += e * e;
        max_[ju] = std::max(max_[ju], std::abs(e));
    }
    // against the subject, as every stage of the limb-direction table
    const std::array<Vec3, 4> subject = naoLimbDirections(f.subject);
    const std::array<Vec3, 4> played = naoLimbDirections(q);
    const LimbErrors e = q == f.subject ? LimbErrors{} : limbErrorsBetween(subject, played);
    for (std::size_t l = 0; l < 4; ++l) limb_[l].add(e.deg[l]);
    limb_[4].add(e.meanDeg());
    if (limb_series_) {
        std::string& b = limb_series_->buf();
        b += f.limb;
        b += ',';
        appendNumber(b, e.meanDeg());
        b += '\n';
        if (!live_) limb_series_->maybeFlush();
    }
    // against the human angles, as the command stage's block: the target and the keys
    // (the human angles are the subject's without --ik-continuity; the keys often the target)
    const std::array<Vec3, 4> human = f.human == f.subject ? subject : naoLimbDirections(f.human);
    const LimbErrors ec = f.human == f.subject ? e : limbErrorsBetween(human, played);
    const LimbErrors et = f.target == q ? ec : limbErrorsBetween(human, naoLimbDirections(f.target));
    for (std::size_t l = 0; l < 4; ++l) {
        target_sum_[l] += et.deg[l];
        command_sum_[l] += ec.deg[l];
    }
    ++samples_;
}

void PlayedFrames::finish() {
    resolve();
    if (!head_.empty() || !tail_.empty() || spooled_ > 0 || !key_times_.empty())
        throw Error(ExitCode::software, "internal error: " +
                                            std::to_string(head_.size() + tail_.size() + static_cast<std::size_t>(spooled_)) +
                                            " frames without the keys they are played at");
    if (traj_) traj_->maybeFlush();
    if (limb_series_) limb_series_->maybeFlush();
}

PlayedSummary PlayedFrames::summary() const {
    PlayedSummary s;
    s.samples = samples_;
    s.sumsq = sumsq_;
    s.max = max_;
    for (std::size_t l = 0; l < 5; ++l) {
        s.limb_mean_deg[l] = limb_[l].mean();
        s.limb_p95_deg[l] = limb_[l].quantile(0.95);
    }
    if (samples_ > 0)
        for (std::size_t l = 0; l < 4; ++l) {
            s.target_deg[l] = target_sum_[l] / static_cast<double>(samples_);
            s.command_deg[l] = command_sum_[l] / static_cast<double>(samples_);
        }
    return s;
}

}  // namespace obc
