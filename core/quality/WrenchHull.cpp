#include "quality/WrenchHull.h"

#include <algorithm>
#include <limits>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace trigrasp::quality {

struct WrenchHull::Context {
    qhT qh;
};

WrenchHull::WrenchHull() : qh_(std::make_unique<Context>()) {
    quiet_ = std::fopen("/dev/null", "w");
}

WrenchHull::~WrenchHull() {
    if (quiet_) std::fclose(quiet_);
}

HullResult WrenchHull::compute(const double* points, int count, bool withVolume) {
    HullResult r;
    if (count < 7) return r;
    qhT* qh = &qh_->qh;
    // Qhull's defaults in 6-D: merged facets ('C-0 Qx'), exact hyperplanes of
    // the merged facets; no output file, so nothing is printed.
    char flags[] = "qhull";
    qh_zero(qh, quiet_ ? quiet_ : stderr);
    const int exitcode = qh_new_qhull(qh, 6, count, const_cast<coordT*>(points), False, flags,
                                      nullptr, quiet_ ? quiet_ : stderr);
    if (exitcode == 0) {
        r.fullDimensional = true;
        double inside = std::numeric_limits<double>::infinity();
        for (facetT* f = qh->facet_list; f && f->next; f = f->next)
            inside = std::min(inside, -f->offset);
        r.insideDistance = inside;
        if (withVolume) {
            qh_getarea(qh, qh->facet_list);
            r.volume = qh->totvol;
        }
    }
    qh_freeqhull(qh, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(qh, &curlong, &totlong);
    return r;
}

}  // namespace trigrasp::quality
