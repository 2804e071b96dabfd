#include "ui/bench_support.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <random>
#include <thread>
#include <vector>

namespace mf::cli {

Timing measure(const std::function<void()>& work, double minSeconds) {
    using Clock = std::chrono::steady_clock;
    work();
    std::vector<double> seconds;
    double total = 0;
    while (seconds.size() < 7 || total < minSeconds) {
        const auto start = Clock::now();
        work();
        const double s = std::chrono::duration<double>(Clock::now() - start).count();
        seconds.push_back(s);
        total += s;
    }
    std::sort(seconds.begin(), seconds.end());
    return {seconds[seconds.size() / 2], seconds.front(), static_cast<int>(seconds.size())};
}

std::string cpuName() {
    std::ifstream in("/proc/cpuinfo");
    for (std::string line; std::getline(in, line);)
        if (line.starts_with("model name"))
            if (auto colon = line.find(':'); colon != std::string::npos) return line.substr(colon + 2);
    return "unknown";
}

void writeMachine(JsonWriter& json) {
    json.key("machine").beginObject().key("cpu").value(cpuName());
    json.key("hardware_threads").value(static_cast<int>(std::thread::hardware_concurrency())).endObject();
}

Surface<double> benchmarkSurface() {
    std::mt19937 rng(2026);
    std::uniform_real_distribution<double> weight(1.0, 2.0), bump(-0.1, 0.1);
    Surface<double> s;
    s.rows = s.cols = 8;
    s.knotsU = s.knotsV = {0, 0, 0, 0, 0.2, 0.4, 0.6, 0.8, 1, 1, 1, 1};
    for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 8; ++j) {
            const Vec3<double> p(i / 7.0, j / 7.0, 0.2 * std::sin(i) * std::cos(j) + bump(rng));
            s.controlPoints.push_back(homogeneous(p, weight(rng)));
        }
    return s;
}

}  // namespace mf::cli
