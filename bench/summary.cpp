#include "summary.h"

#include "peers.h"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace rt::bench {

namespace {

bool sameCase(const BenchCase& a, const BenchCase& b) {
    return a.group == b.group && a.scene == b.scene && a.method == b.method && a.accel == b.accel &&
           a.sampling == b.sampling;
}

std::string samplingLabel(const Sampling& s) {
    char text[32];
    if (s.adaptive) std::snprintf(text, sizeof text, "adaptive %g", double(s.threshold));
    else std::snprintf(text, sizeof text, "%d", samplesPerPixel(s));
    return text;
}

}  // namespace

void printSummary(const Plan& plan, const std::vector<Measurement>& measurements, std::ostream& out) {
    char line[256];
    std::snprintf(line, sizeof line, "%-16s %-10s %-13s %-8s %-5s %-12s %11s %8s %7s %9s %8s\n", "scene",
                  "group", "peer", "method", "accel", "spp", "median ms", "x cpu", "rays/px", "bad %",
                  "PSNR dB");
    out << line;
    for (const Measurement& m : measurements) {
        const Scene& scene = plan.scenes[m.what.scene].scene;
        double ratio = NAN;
        for (const Measurement& r : measurements)
            if (r.what.peer == referencePeer && sameCase(r.what, m.what)) ratio = m.medianMs / r.medianMs;
        const double raysPerPixel = double(m.primaryRays) / (double(scene.width) * scene.height);
        std::string bad = "", psnr = "";
        if (m.sampling) {
            char text[32];
            std::snprintf(text, sizeof text, "%.3f", 100 * m.sampling->badFraction);
            bad = text;
            std::snprintf(text, sizeof text, "%.1f", m.sampling->psnr);
            psnr = text;
        }
        const bool own = peerNamed(m.what.peer).ownArithmetic;
        if (own)  // against the CPU backend's default: auto, with the acceleration it picks
            for (const Measurement& r : measurements)
                if (r.what.peer == referencePeer && r.what.group == m.what.group &&
                    r.what.scene == m.what.scene && r.what.method == Method::automatic &&
                    r.what.accel == Accel::automatic && samplesPerPixel(r.what.sampling) == 1 &&
                    !r.what.sampling.adaptive)
                    ratio = m.medianMs / r.medianMs;
        std::snprintf(line, sizeof line, "%-16s %-10s %-13s %-8s %-5s %-12s %11.2f %8.2f %7.2f %9s %8s\n",
                      plan.scenes[m.what.scene].name.c_str(), m.what.group.c_str(),
                      m.what.peer.c_str(), own ? "own" : std::string(methodInfo(m.what.method).name).c_str(),
                      own ? "own" : accelName(m.what.accel),
                      samplingLabel(m.what.sampling).c_str(), m.medianMs, ratio, raysPerPixel,
                      bad.c_str(), psnr.c_str());
        out << line;
    }
}

}  // namespace rt::bench
