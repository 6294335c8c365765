#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include <fmt/format.h>
#include <catch2/catch_approx.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/generators/catch_generators.hpp>

#include "accelcal/conversions.hpp"
#include "app/procedures.hpp"
#include "app/sampling.hpp"
#include "device/fake_device.hpp"

using namespace accelcal;

namespace {

struct Bench {
    explicit Bench(int bits = 14, unsigned seed = 1) : device(bits, seed) {}
    FakeDevice device;
    SilentFeedback feedback;
    CancelToken cancel;
    ProcedureOptions options = [] {
        ProcedureOptions o;
        o.timeout = std::chrono::milliseconds(3000);
        return o;
    }();
    int persisted = 0;
    Persist persist = [this](const CalibrationRecord&) -> Result<void> {
        ++persisted;
        return success();
    };
    ProcedureEnv env() { return ProcedureEnv{device, feedback, cancel}; }
};

double max_abs_mg(const Vec3& v) {
    return 1e3 * std::max({std::fabs(v[0]), std::fabs(v[1]), std::fabs(v[2])});
}

Vec3 random_bias(unsigned seed, double max_g) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(-max_g, max_g);
    return {d(rng), d(rng), d(rng)};
}

void check_settings_restored(FakeDevice& device, double scale, double odr, int osr) {
    CHECK(*device.scale() == scale);
    CHECK(*device.sampling_frequency() == odr);
    CHECK(*device.oversampling_ratio() == osr);
}

}  // namespace

TEST_CASE("flat calibrates every resolution to within 1.25 mg", "[procedures][flat]") {
    const int bits = GENERATE(14, 12, 10);
    const unsigned seed = GENERATE(1u, 2u, 3u);
    Bench bench(bits, seed);
    bench.device.physics.bias_g = random_bias(seed * 17, 0.1);
    bench.device.physics.noise_g = bits == 10 ? 0.003 : 0.001;
    const double user_scale = *bench.device.scale();
    auto record = run_flat(bench.env(), bench.options, bench.persist);
    REQUIRE(record.ok());
    CHECK(record->pass);
    CHECK(bench.persisted == 1);
    CHECK(max_abs_mg(bench.device.true_offset_g()) <= 1.25);
    REQUIRE(record->as_left_lsb.has_value());
    CHECK(*record->as_left_lsb == *bench.device.calibbias());
    CHECK(record->counts_per_g == (1 << (bits - 2)));  // calibrated at 2 g
    check_settings_restored(bench.device, user_scale, 50.0, 4);
}

TEST_CASE("flat starts from the current calibbias without clearing it", "[procedures][flat]") {
    Bench bench(12, 4);
    bench.device.physics.bias_g = {0.031, -0.044, 0.012};
    REQUIRE(bench.device.set_calibbias(Axis::x, 40).ok());
    REQUIRE(bench.device.set_calibbias(Axis::y, -90).ok());
    bench.device.calibbias_history.clear();
    auto record = run_flat(bench.env(), bench.options, bench.persist);
    REQUIRE(record.ok());
    CHECK(record->as_found_lsb == Triple{40, -90, 0});
    CHECK(max_abs_mg(bench.device.true_offset_g()) <= 1.25);
    // No write ever zeroed the registers on the way.
    for (const Triple& t : bench.device.calibbias_history) {
        CHECK(t != Triple{0, 0, 0});
    }
}

TEST_CASE("flat with another face up", "[procedures][flat]") {
    Bench bench(14, 5);
    bench.device.physics.gravity_g = {0.0, -1.0, 0.0};
    bench.device.physics.bias_g = {-0.02, 0.05, 0.015};
    bench.options.face = Face{Axis::y, -1};
    auto record = run_flat(bench.env(), bench.options, bench.persist);
    REQUIRE(record.ok());
    CHECK(max_abs_mg(bench.device.true_offset_g()) <= 1.25);
}

TEST_CASE("the default sample count follows the measured noise", "[procedures][flat]") {
    Bench quiet(14, 6);
    quiet.device.physics.noise_g = 0.001;
    Bench noisy(14, 6);
    noisy.device.physics.noise_g = 0.004;
    auto a = run_flat(quiet.env(), quiet.options, quiet.persist);
    auto b = run_flat(noisy.env(), noisy.options, noisy.persist);
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    // N = (3 sigma / 0.2 mg)^2 with LNOISE on (sigma x 99/126): 139 at 1 mg, 2222 at 4 mg.
    CHECK(a->samples_per_face > 110);
    CHECK(a->samples_per_face < 170);
    CHECK(b->samples_per_face > 1800);
    CHECK(b->samples_per_face < 2700);
    CHECK(max_abs_mg(noisy.device.true_offset_g()) <= 1.25);
}

TEST_CASE("the 10-bit part's rounding costs at most the pose budget", "[procedures][flat]") {
    // Typical parts at 800 Hz with LNOISE: 1.98 mg of noise, and the 8453's 3.9 mg count
    // on top: (3 x 2.28 mg / 0.2 mg)^2 = 1169 samples, 1.46 s, without the budget; 882 from
    // the noise alone. The 12-bit part's quarter-mg count leaves it at about 900. The
    // estimated noise floor wanders, and the noise's own share of it sets the count when it
    // asks for more than the budget: the 10-bit part is held near the 12-bit one instead of
    // 1.32 times it.
    std::map<int, double> device_s;
    for (const int bits : {12, 10}) {
        const int boards = 8;
        for (int seed = 31; seed < 31 + boards; ++seed) {
            Bench bench(bits, static_cast<unsigned>(seed));
            bench.device.physics.noise_g = 0.00198 * 126.0 / 99.0;
            bench.device.physics.bias_g = random_bias(static_cast<unsigned>(seed), 0.03);
            auto record = run_flat(bench.env(), bench.options, bench.persist);
            REQUIRE(record.ok());
            CHECK(record->pass);
            CHECK(max_abs_mg(bench.device.true_offset_g()) <= 1.25);
            device_s[bits] += record->device_time_s / boards;
        }
    }
    INFO("10-bit " << device_s[10] << " s, 12-bit " << device_s[12] << " s per board");
    CHECK(device_s[10] <= 1.15 * device_s[12]);
    CHECK(device_s[10] <= 1.32);
    CHECK(device_s[12] >= 1.0);
}

TEST_CASE("flat spends its samples once: still windows and the check count towards the average",
          "[procedures][flat]") {
    const int bits = GENERATE(14, 12, 10);
    Bench bench(bits, 21);
    bench.device.physics.noise_g = 0.004;
    bench.device.physics.bias_g = {0.012, -0.027, 0.018};
    auto record = run_flat(bench.env(), bench.options, bench.persist);
    REQUIRE(record.ok());
    CHECK(max_abs_mg(bench.device.true_offset_g()) <= 1.25);
    // 50 Hz in the fake: 12-sample windows, of which the judge needs 3 to agree. Before the
    // estimate was shared, the re-measurement alone took samples_per_face again.
    const std::size_t window = 12;
    CHECK(bench.device.samples_taken() <= record->samples_per_face + window);
    CHECK(bench.device.samples_taken() >= record->samples_per_face);
    // Still from the first sample: nothing was spent waiting for the board.
    CHECK(record->waiting_time_s == 0.0);
    // The as-found average, then the shorter check after the write.
    REQUIRE(record->faces.size() >= 2);
    CHECK(record->faces[1].face == "+Z (after the write)");
    CHECK(record->faces[1].samples < record->faces[0].samples / 4);
}

TEST_CASE("a board bumped between the average and the check fails and restores",
          "[procedures][flat][rollback]") {
    Bench bench(14, 22);
    bench.device.physics.bias_g = {0.020, 0.010, -0.015};
    const Triple as_found = *bench.device.calibbias();
    // A 1 degree tilt about Y once the first write is in: 17 mg on X.
    bench.device.on_sample = [&](std::size_t, FakeDevice::Physics& p) {
        if (!bench.device.calibbias_history.empty()) {
            p.gravity_g = {0.01745, 0.0, 0.99985};
        }
    };
    auto record = run_flat(bench.env(), bench.options, bench.persist);
    REQUIRE_FALSE(record.ok());
    CHECK(record.error().kind == ErrorKind::procedure);
    CHECK(record.error().message.find("the board moved") != std::string::npos);
    CHECK(record.error().message.find("restoring the as-found calibbias: done") !=
          std::string::npos);
    CHECK(*bench.device.calibbias() == as_found);
    CHECK(bench.persisted == 0);
}

TEST_CASE("a part whose OFF step is not 1/512 g is refused, not half calibrated",
          "[procedures][flat][rollback]") {
    Bench bench(14, 23);
    bench.device.physics.bias_g = {0.060, -0.050, 0.0};
    bench.device.physics.off_step_g = 1.0 / 400.0;
    auto record = run_flat(bench.env(), bench.options, bench.persist);
    REQUIRE_FALSE(record.ok());
    CHECK(record.error().message.find("do not add 1/512 g per LSB") != std::string::npos);
    CHECK(*bench.device.calibbias() == Triple{0, 0, 0});
    CHECK(bench.persisted == 0);
}

TEST_CASE("a failed register write restores the as-found calibbias", "[procedures][rollback]") {
    const int nth = GENERATE(1, 2, 3);
    Bench bench(14, 7);
    bench.device.physics.bias_g = {0.05, 0.02, -0.03};
    REQUIRE(bench.device.set_calibbias(Axis::z, 9).ok());
    const Triple as_found = *bench.device.calibbias();
    const double user_scale = *bench.device.scale();
    bench.device.fail_calibbias_write_nth = nth;
    auto record = run_flat(bench.env(), bench.options, bench.persist);
    REQUIRE_FALSE(record.ok());
    CHECK(record.error().kind == ErrorKind::device);
    CHECK(record.error().message.find("restoring the as-found calibbias: done") !=
          std::string::npos);
    CHECK(*bench.device.calibbias() == as_found);
    CHECK(bench.persisted == 0);
    check_settings_restored(bench.device, user_scale, 50.0, 4);
}

TEST_CASE("a device error while re-measuring restores the as-found calibbias",
          "[procedures][rollback]") {
    Bench bench(12, 8);
    bench.device.physics.bias_g = {0.05, 0.02, -0.03};
    bench.device.on_sample = [&](std::size_t, FakeDevice::Physics&) {
        if (!bench.device.calibbias_history.empty()) {
            bench.device.fail_sampling = true;
        }
    };
    auto record = run_flat(bench.env(), bench.options, bench.persist);
    REQUIRE_FALSE(record.ok());
    CHECK(*bench.device.calibbias() == Triple{0, 0, 0});
    CHECK_FALSE(bench.device.calibbias_history.empty());
}

TEST_CASE("a failure to save the calibration rolls the registers back", "[procedures][rollback]") {
    Bench bench(12, 9);
    bench.device.physics.bias_g = {0.05, 0.02, -0.03};
    bench.persist = [](const CalibrationRecord&) -> Result<void> {
        return make_error(ErrorKind::store, "disk full");
    };
    auto record = run_flat(bench.env(), bench.options, bench.persist);
    REQUIRE_FALSE(record.ok());
    CHECK(record.error().kind == ErrorKind::store);
    CHECK(*bench.device.calibbias() == Triple{0, 0, 0});
}

TEST_CASE("Ctrl-C after the write restores the as-found calibbias", "[procedures][rollback]") {
    Bench bench(14, 10);
    bench.device.physics.bias_g = {0.05, 0.02, -0.03};
    bench.device.on_sample = [&](std::size_t, FakeDevice::Physics&) {
        if (!bench.device.calibbias_history.empty()) {
            bench.cancel.cancel();
        }
    };
    auto record = run_flat(bench.env(), bench.options, bench.persist);
    REQUIRE_FALSE(record.ok());
    CHECK(record.error().kind == ErrorKind::procedure);
    CHECK(record.error().message.find("interrupted") != std::string::npos);
    CHECK(*bench.device.calibbias() == Triple{0, 0, 0});
}

TEST_CASE("a board that moves while measured is refused", "[procedures][motion]") {
    Bench bench(14, 11);
    // Still long enough to pass the wait, then it starts to tilt.
    bench.device.on_sample = [](std::size_t n, FakeDevice::Physics& p) {
        if (n > 200) {
            const double a = 0.0005 * static_cast<double>(n - 200);
            p.gravity_g = {std::sin(a), 0.0, std::cos(a)};
        }
    };
    bench.options.samples = 400;
    auto record = run_flat(bench.env(), bench.options, bench.persist);
    REQUIRE_FALSE(record.ok());
    CHECK(record.error().kind == ErrorKind::procedure);
    CHECK(record.error().message.find("not still") != std::string::npos);
    CHECK(bench.device.calibbias_history.empty());
}

TEST_CASE("a vibrating board is refused after the timeout", "[procedures][motion]") {
    Bench bench(14, 12);
    bench.device.physics.vibration_g = 0.05;
    bench.options.timeout = std::chrono::milliseconds(300);
    auto record = run_flat(bench.env(), bench.options, bench.persist);
    REQUIRE_FALSE(record.ok());
    CHECK(record.error().kind == ErrorKind::procedure);
    CHECK(record.error().message.find("vibrating") != std::string::npos);
    CHECK(bench.device.calibbias_history.empty());
}

TEST_CASE("flat refuses the wrong face", "[procedures][flat]") {
    Bench bench(14, 13);
    bench.device.physics.gravity_g = {1.0, 0.0, 0.0};
    auto record = run_flat(bench.env(), bench.options, bench.persist);
    REQUIRE_FALSE(record.ok());
    CHECK(record.error().message.find("wrong face: +X is up, expected +Z") != std::string::npos);
    CHECK(record.error().message.find("no register was written") != std::string::npos);
    CHECK(bench.device.calibbias_history.empty());
}

TEST_CASE("an offset beyond the register is a measured FAIL, refused quickly with axis and value",
          "[procedures][range]") {
    Bench bench(12, 14);
    bench.device.physics.bias_g = {0.01, 0.3, 0.0};
    REQUIRE(bench.device.set_calibbias(Axis::x, 5).ok());
    bench.device.calibbias_history.clear();
    auto record = run_flat(bench.env(), bench.options, bench.persist);
    REQUIRE(record.ok());
    CHECK_FALSE(record->pass);
    CHECK(record->failure.find("axis Y needs an offset of -30") != std::string::npos);
    const auto reach =
        std::find_if(record->checks.begin(), record->checks.end(),
                     [](const LimitCheck& c) { return c.name == "register_reach_mg"; });
    REQUIRE(reach != record->checks.end());
    CHECK_FALSE(reach->pass);
    CHECK(reach->value == Catch::Approx(300.0).margin(2.0));
    CHECK(reach->limit == Catch::Approx(250.98).margin(0.01));
    // The still windows and one short average, not a wait for the timeout.
    CHECK(bench.device.samples_taken() < 1000);
    CHECK(bench.device.calibbias_history.empty());
    CHECK(*bench.device.calibbias() == Triple{5, 0, 0});
    CHECK(bench.persisted == 0);
}

TEST_CASE("flat on a steep lean fails measured and asks whether the board is level",
          "[procedures][range]") {
    Bench bench(14, 31);
    const double lean = 40.0 * 3.14159265358979 / 180.0;
    bench.device.physics.gravity_g = {std::sin(lean), 0.0, std::cos(lean)};
    auto record = run_flat(bench.env(), bench.options, bench.persist);
    REQUIRE(record.ok());
    CHECK_FALSE(record->pass);
    CHECK(record->failure.find("axis X needs an offset of -642.") != std::string::npos);
    CHECK(record->failure.find("is the board level with +Z up?") != std::string::npos);
    CHECK(bench.device.calibbias_history.empty());
}

TEST_CASE("a still part noisier than its limit is a measured FAIL, not a timeout",
          "[procedures][noise]") {
    Bench bench(14, 26);
    // White noise, 15 mg per sample at the fake's LNOISE: the part's own, not a vibration.
    bench.device.physics.noise_g = 0.015 * 126.0 / 99.0;
    auto record = run_flat(bench.env(), bench.options, bench.persist);
    REQUIRE(record.ok());
    CHECK_FALSE(record->pass);
    CHECK(record->failure.find("too noisy") != std::string::npos);
    CHECK(bench.device.samples_taken() < 2000);
    CHECK(bench.device.calibbias_history.empty());
    CHECK(bench.persisted == 0);
}

TEST_CASE("a still board whose offsets put |g| at 0.87 or 1.2 g calibrates flat",
          "[procedures][flat][offsets]") {
    const Vec3 bias = GENERATE(Vec3{0.05, -0.05, -0.135}, Vec3{0.195, 0.195, 0.17});
    Bench bench(14, 27);
    bench.device.physics.bias_g = bias;
    auto record = run_flat(bench.env(), bench.options, bench.persist);
    REQUIRE(record.ok());
    CHECK(record->pass);
    CHECK(max_abs_mg(bench.device.true_offset_g()) <= 1.25);
}

TEST_CASE("failed limits leave the as-found calibbias and save nothing", "[procedures][limits]") {
    Bench bench(14, 15);
    bench.device.physics.bias_g = {0.05, 0.02, -0.03};
    bench.options.limits.max_offset_mg = 20.0;
    auto record = run_flat(bench.env(), bench.options, bench.persist);
    REQUIRE(record.ok());
    CHECK_FALSE(record->pass);
    CHECK(bench.persisted == 0);
    CHECK(*bench.device.calibbias() == Triple{0, 0, 0});
}

TEST_CASE("zero makes a tilted pose read as flat", "[procedures][zero]") {
    Bench bench(14, 16);
    const double tilt = 10.0 * 3.14159265358979 / 180.0;
    bench.device.physics.gravity_g = {0.0, std::sin(tilt), std::cos(tilt)};
    auto record = run_zero(bench.env(), bench.options, bench.persist);
    REQUIRE(record.ok());
    CHECK(record->pass);
    // Y absorbed sin(10 deg) = 173.6 mg: -89 LSB.
    CHECK((*record->as_left_lsb)[1] == -89);
    REQUIRE(record->residual_g.has_value());
    CHECK(max_abs_mg(*record->residual_g) <= 1.25);
}

TEST_CASE("zero at the note's 15 degrees exceeds the register on one axis", "[procedures][zero]") {
    Bench bench(14, 17);
    const double tilt = 15.0 * 3.14159265358979 / 180.0;
    bench.device.physics.gravity_g = {0.0, std::sin(tilt), std::cos(tilt)};
    auto record = run_zero(bench.env(), bench.options, bench.persist);
    REQUIRE_FALSE(record.ok());
    CHECK(record.error().kind == ErrorKind::range);
    CHECK(record.error().message.find("axis Y needs an offset of -258.") != std::string::npos);
    CHECK(bench.device.calibbias_history.empty());
}

TEST_CASE("verify measures without writing", "[procedures][verify]") {
    Bench bench(14, 18);
    bench.device.physics.bias_g = {0.004, 0.0, 0.0};
    bench.options.limits.max_residual_mg = 2.0;
    auto record = run_verify(bench.env(), bench.options);
    REQUIRE(record.ok());
    CHECK_FALSE(record->pass);
    CHECK((*record->residual_g)[0] * 1e3 == Catch::Approx(4.0).margin(0.3));
    CHECK(bench.device.calibbias_history.empty());
}

TEST_CASE("verify after six positions judges the vertical axis by the saved sensitivity",
          "[procedures][verify]") {
    Bench bench(14, 19);
    // A calibrated part (no 0 g offset left) 1.2 % sensitive on Z: it reads 1.012 g on +Z.
    bench.device.physics.gain = {1.0, 1.0, 1.012};
    auto plain = run_verify(bench.env(), bench.options);
    REQUIRE(plain.ok());
    CHECK_FALSE(plain->pass);
    CHECK((*plain->residual_g)[2] * 1e3 == Catch::Approx(12.0).margin(0.5));
    bench.options.saved_sensitivity = Vec3{1.0, 1.0, 1.012};
    auto six = run_verify(bench.env(), bench.options);
    REQUIRE(six.ok());
    CHECK(six->pass);
    CHECK(std::fabs((*six->residual_g)[2]) * 1e3 < 0.5);
    CHECK(bench.device.calibbias_history.empty());
}

namespace {

// Turns the board to the next face every `dwell` samples, through a tilt in between.
void rotate_through_faces(FakeDevice& device, std::size_t dwell) {
    device.on_sample = [dwell](std::size_t n, FakeDevice::Physics& p) {
        static constexpr std::array<Face, 6> order{Face{Axis::z, +1}, Face{Axis::x, -1},
                                                   Face{Axis::y, +1}, Face{Axis::z, -1},
                                                   Face{Axis::x, +1}, Face{Axis::y, -1}};
        const std::size_t step = std::min<std::size_t>(n / dwell, 5);
        const bool turning = step < 5 && n % dwell < dwell / 10 && n >= dwell;
        p.gravity_g = turning ? Vec3{0.577, 0.577, 0.577} : order[step].gravity();
    };
}

// One fixture-mode call per face, the board turned between them; the record of the sixth,
// or none if a call failed or completed early. No register is written before the sixth.
std::optional<CalibrationRecord> run_fixture_faces(Bench& bench) {
    static constexpr std::array<Face, 6> order{Face{Axis::x, +1}, Face{Axis::z, -1},
                                               Face{Axis::y, +1}, Face{Axis::x, -1},
                                               Face{Axis::y, -1}, Face{Axis::z, +1}};
    std::optional<SixPositionState> state;
    for (std::size_t k = 0; k < order.size(); ++k) {
        bench.device.physics.gravity_g = order[k].gravity();
        auto step = run_six_fixture(bench.env(), bench.options, order[k], state, bench.persist);
        REQUIRE(step.ok());
        CHECK(step->complete == (k == 5));
        if (!step->complete) {
            CHECK(bench.device.calibbias_history.empty());
        } else if (k == 5) {
            return step->record;
        }
        state = step->state;
    }
    return std::nullopt;
}

}  // namespace

TEST_CASE("six-position operator mode follows the board face by face", "[procedures][six]") {
    Bench bench(14, 19);
    bench.device.physics.bias_g = {0.025, -0.04, 0.06};
    bench.device.physics.gain = {1.02, 0.985, 1.01};
    rotate_through_faces(bench.device, 3000);
    auto record = run_six_operator(bench.env(), bench.options, bench.persist);
    REQUIRE(record.ok());
    CHECK(record->pass);
    CHECK(max_abs_mg(bench.device.true_offset_g()) <= 1.25);
    REQUIRE(record->six.has_value());
    CHECK(record->six->sensitivity[0] == Catch::Approx(1.02).margin(0.001));
    CHECK(record->six->sensitivity[1] == Catch::Approx(0.985).margin(0.001));
    CHECK(record->six->offset_midpoint[2] == Catch::Approx(0.06).margin(0.0005));
    REQUIRE(record->lsq.has_value());
    CHECK(record->lsq->model.matrix[2][2] == Catch::Approx(1.01).margin(0.001));
    CHECK(record->faces.size() == 7);
}

TEST_CASE("operator mode counts the wait for each turn apart from the measuring",
          "[procedures][six]") {
    Bench bench(14, 19);
    bench.device.physics.bias_g = {0.01, 0.02, -0.015};
    // The board spends 3000 samples on each face, of which the helper needs 500 and its
    // stillness windows; the rest is the operator's.
    rotate_through_faces(bench.device, 3000);
    bench.options.samples = 500;
    auto record = run_six_operator(bench.env(), bench.options, bench.persist);
    REQUIRE(record.ok());
    CHECK(record->pass);
    const auto taken = static_cast<double>(bench.device.samples_taken());
    REQUIRE(record->device_time_s > 0.0);
    const double odr = taken / record->device_time_s;
    const double window = std::clamp(odr / 4.0, 8.0, 64.0);
    const double waiting = record->waiting_time_s * odr;
    CHECK(waiting >= 5 * (3000 - 500 - 3 * window));
    // Six faces of 500 samples and the check on the verify face, a straddled window each.
    CHECK(taken - waiting <= 7 * (500 + window));
    CHECK(taken - waiting >= 6 * 500);
}

TEST_CASE("six sizes the faces after the first from the noise measured on the faces before",
          "[procedures][six]") {
    // A few windows' noise floor wanders by a tenth, and the sample count with its square.
    // Every face after the first must get the count its measured noise asks for:
    // (3 sigma / 0.2 mg)^2, sigma the per-sample noise of all the faces, pooled. The second
    // face knows only the first face's noise: 960 samples on this board against 906 from
    // all six. Sized as before, from the first face's windows alone, every face took 1090.
    Bench bench(12, 27);
    bench.device.physics.noise_g = 0.00198 * 126.0 / 99.0;
    bench.device.physics.bias_g = {0.012, -0.02, 0.015};
    rotate_through_faces(bench.device, 3000);
    auto record = run_six_operator(bench.env(), bench.options, bench.persist);
    REQUIRE(record.ok());
    CHECK(record->pass);
    REQUIRE(record->faces.size() == 7);
    Vec3 weighted{};
    double dof = 0.0;
    for (std::size_t i = 0; i < 6; ++i) {
        const FaceAverage& f = record->faces[i];
        for (std::size_t axis = 0; axis < 3; ++axis) {
            weighted[axis] +=
                static_cast<double>(f.samples - 1) * f.noise_g[axis] * f.noise_g[axis];
        }
        dof += static_cast<double>(f.samples - 1);
    }
    const double sigma = std::sqrt(std::max({weighted[0], weighted[1], weighted[2]}) / dof);
    const double wanted =
        std::pow(bench.options.noise_sigmas * sigma / bench.options.noise_target_g, 2.0);
    for (std::size_t i = 1; i < 6; ++i) {
        INFO("face " << record->faces[i].face << ": " << record->faces[i].samples
                     << " samples, the noise asks for " << wanted);
        CHECK(std::fabs(static_cast<double>(record->faces[i].samples) - wanted) <= 0.08 * wanted);
    }
}

TEST_CASE("six-position fixture mode keeps faces between calls", "[procedures][six]") {
    Bench bench(12, 20);
    bench.device.physics.bias_g = {-0.03, 0.02, 0.05};
    const std::optional<CalibrationRecord> record = run_fixture_faces(bench);
    REQUIRE(record.has_value());
    CHECK(max_abs_mg(bench.device.true_offset_g()) <= 1.25);
    CHECK(bench.persisted == 1);
}

TEST_CASE("six-position fixture mode passes a typical part with gain and cross-axis errors",
          "[procedures][six]") {
    // 1 to 1.5 % gain and 0.2 to 0.5 % cross-axis, inside the part's typical figures: the
    // verify face's horizontal axes read the cross-axis terms, which only the six cancel.
    Bench bench(14, 22);
    bench.device.physics.bias_g = {0.017, -0.012, 0.03};
    bench.device.physics.gain = {1.015, 0.988, 1.012};
    bench.device.physics.cross = {Vec3{0.0, 0.003, -0.002}, Vec3{0.004, 0.0, 0.0025},
                                  Vec3{-0.0035, 0.005, 0.0}};
    const std::optional<CalibrationRecord> record = run_fixture_faces(bench);
    REQUIRE(record.has_value());
    CHECK(record->pass);
    CHECK(bench.persisted == 1);
    CHECK(max_abs_mg(bench.device.true_offset_g()) <= 1.25);
}

TEST_CASE("six-position calibrates a still board whose offsets put |g| at 0.87 or 1.2 g",
          "[procedures][six][offsets]") {
    const Vec3 bias = GENERATE(Vec3{0.05, -0.05, -0.135}, Vec3{0.195, 0.195, 0.17});
    SECTION("fixture mode") {
        Bench bench(14, 28);
        bench.device.physics.bias_g = bias;
        const std::optional<CalibrationRecord> record = run_fixture_faces(bench);
        REQUIRE(record.has_value());
        CHECK(record->pass);
        CHECK(max_abs_mg(bench.device.true_offset_g()) <= 1.25);
    }
    SECTION("operator mode") {
        Bench bench(14, 29);
        bench.device.physics.bias_g = bias;
        rotate_through_faces(bench.device, 3000);
        auto record = run_six_operator(bench.env(), bench.options, bench.persist);
        REQUIRE(record.ok());
        CHECK(record->pass);
        CHECK(max_abs_mg(bench.device.true_offset_g()) <= 1.25);
    }
}

TEST_CASE("six-position with an offset beyond the register fails measured, writing nothing",
          "[procedures][range][six]") {
    Bench bench(14, 25);
    bench.device.physics.bias_g = {0.02, -0.27, 0.01};
    const std::optional<CalibrationRecord> record = run_fixture_faces(bench);
    REQUIRE(record.has_value());
    CHECK_FALSE(record->pass);
    CHECK(record->failure.find("axis Y needs an offset of +27") != std::string::npos);
    CHECK(bench.device.calibbias_history.empty());
    CHECK(bench.persisted == 0);
}

TEST_CASE("fixture mode refuses the wrong face and keeps the state", "[procedures][six]") {
    Bench bench(12, 21);
    bench.device.physics.gravity_g = {0.0, 0.0, 1.0};
    auto step =
        run_six_fixture(bench.env(), bench.options, Face{Axis::x, +1}, std::nullopt, bench.persist);
    REQUIRE_FALSE(step.ok());
    CHECK(step.error().message.find("wrong face: +Z is up, expected +X") != std::string::npos);
}

TEST_CASE("registers a driver lost before any write are put back", "[procedures][rollback]") {
    Bench bench(14, 22);
    REQUIRE(bench.device.set_calibbias(Axis::x, 12).ok());
    bench.device.calibbias_history.clear();
    // The part is re-initialised under the procedure (as a driver might after a bus
    // fault) and then the procedure fails.
    bench.device.physics.gravity_g = {1.0, 0.0, 0.0};
    bench.device.on_sample = [&](std::size_t n, FakeDevice::Physics&) {
        if (n == 10) {
            REQUIRE(bench.device.set_calibbias(Axis::x, 0).ok());
        }
    };
    auto record = run_flat(bench.env(), bench.options, bench.persist);
    REQUIRE_FALSE(record.ok());
    CHECK(record.error().message.find("restoring the as-found calibbias: done") !=
          std::string::npos);
    CHECK((*bench.device.calibbias())[0] == 12);
}

TEST_CASE("operator mode verifies once the board lies on a face again", "[procedures][six]") {
    Bench bench(12, 23);
    bench.device.physics.bias_g = {0.02, 0.01, -0.03};
    bench.device.physics.gain = {1.01, 1.0, 0.99};
    const std::array<Face, 6> order{Face{Axis::x, +1}, Face{Axis::x, -1}, Face{Axis::y, +1},
                                    Face{Axis::y, -1}, Face{Axis::z, -1}, Face{Axis::z, +1}};
    // Each face for 3000 samples; once the offsets are written the operator holds the board
    // tilted for a while, then lays it on -X.
    std::optional<std::size_t> written_at;
    bench.device.on_sample = [&](std::size_t n, FakeDevice::Physics& p) {
        if (!written_at && !bench.device.calibbias_history.empty()) {
            written_at = n;
        }
        if (!written_at) {
            p.gravity_g = order[std::min<std::size_t>(n / 3000, 5)].gravity();
        } else if (n < *written_at + 1000) {
            p.gravity_g = {0.577, 0.577, 0.577};
        } else {
            p.gravity_g = {-1.0, 0.0, 0.0};
        }
    };
    bench.options.samples = 500;
    auto record = run_six_operator(bench.env(), bench.options, bench.persist);
    REQUIRE(record.ok());
    CHECK(record->pass);
    CHECK(record->faces.back().face == "-X (verify)");
    CHECK(max_abs_mg(*record->residual_g) <= 1.25);
    CHECK(max_abs_mg(bench.device.true_offset_g()) <= 1.25);
}

TEST_CASE("LNOISE is used while measuring and put back after", "[procedures][settings]") {
    Bench bench(14, 24);
    // The user's 8 g: LNOISE must be off again before the scale goes back.
    REQUIRE(bench.device.set_scale((*bench.device.scale_available())[2]).ok());
    bool seen_low_noise = false;
    bench.device.on_sample = [&](std::size_t, FakeDevice::Physics&) {
        seen_low_noise = seen_low_noise || *bench.device.low_noise();
    };
    auto record = run_flat(bench.env(), bench.options, bench.persist);
    REQUIRE(record.ok());
    CHECK(seen_low_noise);
    CHECK_FALSE(*bench.device.low_noise());
    CHECK(*bench.device.scale() == (*bench.device.scale_available())[2]);
}

namespace {

// Keeps the waiting messages the operator is shown.
class RecordingFeedback : public Feedback {
  public:
    std::vector<std::string> statuses;
    void prompt(std::string_view) override {}
    void status(std::string_view message) override {
        if (message.starts_with("waiting for")) {
            statuses.emplace_back(message);
        }
    }
    void progress(std::string_view, std::size_t, std::size_t) override {}
};

}  // namespace

TEST_CASE("waiting messages name the wait and the time left, at most twice a second",
          "[procedures][feedback]") {
    using namespace std::chrono_literals;
    Bench bench(14, 30);
    RecordingFeedback feedback;
    // The clock runs on the samples fed, at the 800 Hz the procedure picks: 1.25 ms each.
    std::size_t taken = 0;
    const ProcedureEnv env{bench.device, feedback, bench.cancel, [&taken] {
                               return std::chrono::steady_clock::time_point{} + taken * 1250us;
                           }};
    // Turning slowly the whole time: every 64-sample window reads a new angle.
    bench.device.on_sample = [&taken](std::size_t n, FakeDevice::Physics& p) {
        taken = n;
        const double a = 0.0002 * static_cast<double>(n);
        p.gravity_g = {std::sin(a), 0.0, std::cos(a)};
    };
    bench.options.timeout = 10s;
    auto record = run_flat(env, bench.options, bench.persist);
    REQUIRE_FALSE(record.ok());
    CHECK(record.error().message.find(
              "timed out after 10 s waiting for the board to be still: moving") !=
          std::string::npos);
    // 125 windows, each with other numbers in its reason.
    CHECK(bench.device.samples_taken() >= 8000);
    REQUIRE(feedback.statuses.size() >= 2);
    CHECK(feedback.statuses.size() <= 21);
    CHECK(feedback.statuses.front().find("waiting for the board to be still (10 s left)") == 0);
    for (const std::string& status : feedback.statuses) {
        CHECK(status.find(" s left): ") != std::string::npos);
    }
    CHECK(feedback.statuses.back().find("(5 s left): moving") != std::string::npos);
}

namespace {

// A typical board on a table tilted 0.3 degrees about Y; `turned`: rotated 180 degrees
// about the vertical, which reverses the tilt in the board's axes.
void typical_board_on_tilted_table(FakeDevice& device, bool turned) {
    device.physics.bias_g = {0.027, -0.018, 0.012};
    device.physics.gain = {1.012, 0.991, 1.015};
    device.physics.cross = {Vec3{0.0, 0.003, 0.004}, Vec3{-0.002, 0.0, -0.005},
                            Vec3{0.001, 0.002, 0.0}};
    device.physics.gravity_g = {turned ? -0.005236 : 0.005236, 0.0, 0.999986};
}

// The reading of the board lying exactly level, less (0, 0, 1 g), as the registers leave it.
Vec3 level_error(FakeDevice& device) {
    Vec3 out = device.true_offset_g();
    out[0] += device.physics.cross[0][2];
    out[1] += device.physics.cross[1][2];
    out[2] += device.physics.gain[2] - 1.0;
    return out;
}

}  // namespace

TEST_CASE("flat --flip in fixture mode cancels the table's tilt", "[procedures][flip]") {
    Bench bench(14, 41);
    typical_board_on_tilted_table(bench.device, false);
    auto first = run_flat_flip_pose(bench.env(), bench.options, 1, std::nullopt, bench.persist);
    REQUIRE(first.ok());
    CHECK_FALSE(first->complete);
    CHECK(first->record.pass);
    CHECK(bench.device.calibbias_history.empty());
    CHECK(bench.persisted == 0);
    typical_board_on_tilted_table(bench.device, true);
    auto second = run_flat_flip_pose(bench.env(), bench.options, 2, first->state, bench.persist);
    REQUIRE(second.ok());
    CHECK(second->complete);
    CHECK(second->record.pass);
    CHECK(bench.persisted == 1);
    CHECK(max_abs_mg(level_error(bench.device)) <= 1.25);
    REQUIRE(second->record.flip.has_value());
    CHECK(second->record.flip->tilt_deg == Catch::Approx(0.30).margin(0.03));
}

TEST_CASE("flat on the same tilted table takes the tilt as offset", "[procedures][flip]") {
    Bench bench(14, 42);
    typical_board_on_tilted_table(bench.device, false);
    auto record = run_flat(bench.env(), bench.options, bench.persist);
    REQUIRE(record.ok());
    // 5.3 mg of tilt, and up to half a register LSB of rounding.
    CHECK(std::fabs(level_error(bench.device)[0]) * 1e3 == Catch::Approx(5.3).margin(1.0));
    // What it took as offset on X: the bias, the cross-axis term of Z's g and the tilt.
    REQUIRE(record->flat_face.has_value());
    CHECK(record->part_offset_g[0] * 1e3 == Catch::Approx(27.0 + 4.0 + 5.3).margin(0.3));
}

TEST_CASE("flat --flip in operator mode waits for the turn", "[procedures][flip]") {
    Bench bench(12, 43);
    typical_board_on_tilted_table(bench.device, false);
    int prompts = 0;
    auto record = run_flat_flip(bench.env(), bench.options, bench.persist, [&]() -> Result<void> {
        ++prompts;
        typical_board_on_tilted_table(bench.device, true);
        return success();
    });
    REQUIRE(record.ok());
    CHECK(prompts == 1);
    CHECK(record->pass);
    CHECK(max_abs_mg(level_error(bench.device)) <= 1.25);
}

TEST_CASE("flat --flip cancelled at the prompt leaves the board as found",
          "[procedures][flip][rollback]") {
    Bench bench(14, 44);
    typical_board_on_tilted_table(bench.device, false);
    REQUIRE(bench.device.set_calibbias(Axis::x, 7).ok());
    bench.device.calibbias_history.clear();
    auto record = run_flat_flip(bench.env(), bench.options, bench.persist, []() -> Result<void> {
        return make_error(ErrorKind::procedure, "cancelled: the input ended");
    });
    REQUIRE_FALSE(record.ok());
    CHECK(record.error().message.find("cancelled") != std::string::npos);
    CHECK(bench.device.calibbias_history.empty());
    CHECK(*bench.device.calibbias() == Triple{7, 0, 0});
    CHECK(bench.persisted == 0);
}

TEST_CASE("flat --flip refuses a pose 2 without pose 1, a turned face and a leaning table",
          "[procedures][flip]") {
    Bench bench(14, 45);
    typical_board_on_tilted_table(bench.device, true);
    auto orphan = run_flat_flip_pose(bench.env(), bench.options, 2, std::nullopt, bench.persist);
    REQUIRE_FALSE(orphan.ok());
    CHECK(orphan.error().kind == ErrorKind::usage);

    typical_board_on_tilted_table(bench.device, false);
    auto first = run_flat_flip_pose(bench.env(), bench.options, 1, std::nullopt, bench.persist);
    REQUIRE(first.ok());
    bench.device.physics.gravity_g = {0.0, 0.0, -1.0};
    auto turned = run_flat_flip_pose(bench.env(), bench.options, 2, first->state, bench.persist);
    REQUIRE_FALSE(turned.ok());
    CHECK(turned.error().message.find("wrong face for pose 2") != std::string::npos);

    // Over the tilt limit: a measured failure, and nothing written.
    typical_board_on_tilted_table(bench.device, true);
    bench.options.limits.max_tilt_deg = 0.1;
    auto leaning = run_flat_flip_pose(bench.env(), bench.options, 2, first->state, bench.persist);
    REQUIRE(leaning.ok());
    CHECK_FALSE(leaning->record.pass);
    CHECK(leaning->record.failure.find("leans") != std::string::npos);
    CHECK(bench.device.calibbias_history.empty());
    CHECK(bench.persisted == 0);
}

namespace {

// Keeps every progress report: what, done and total.
class ProgressRecorder : public Feedback {
  public:
    std::vector<std::string> reports;
    void prompt(std::string_view) override {}
    void status(std::string_view) override {}
    void progress(std::string_view what, std::size_t done, std::size_t total) override {
        reports.push_back(fmt::format("{} {}/{}", what, done, total));
    }
};

}  // namespace

TEST_CASE("every measurement reports its end, even one its still windows already complete",
          "[procedures][feedback]") {
    using namespace std::chrono_literals;
    FakeDevice device(14, 5);
    ProgressRecorder feedback;
    CancelToken cancel;
    const SamplingContext ctx{device, feedback, cancel, 4096, 0.01, 1000ms, 16};
    SampleStats settled;
    for (int i = 0; i < 40; ++i) {
        settled.add(Vec3{0.0, 0.0, 1.0});
    }

    // A station waits for "averaging face +Z: N samples" to know the face is done.
    auto complete = measure(ctx, 32, "averaging face +Z", settled);
    REQUIRE(complete.ok());
    CHECK(complete->count() == 40);
    CHECK(device.samples_taken() == 0);
    REQUIRE(feedback.reports.size() == 1);
    CHECK(feedback.reports[0] == "averaging face +Z 40/40");

    feedback.reports.clear();
    auto topped_up = measure(ctx, 100, "averaging face -Z", settled);
    REQUIRE(topped_up.ok());
    CHECK(topped_up->count() == 100);
    CHECK(device.samples_taken() >= 60);
    REQUIRE_FALSE(feedback.reports.empty());
    CHECK(feedback.reports.back() == "averaging face -Z 100/100");
}
