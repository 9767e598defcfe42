#include "hw/link/CommandSource.h"

#include <QCoreApplication>

namespace trigrasp::hw {

QString CommandSource::explain(const Verdict& v) const {
    switch (v.reason) {
        case Withheld::None:
            return {};
        case Withheld::Infeasible:
            return QCoreApplication::translate("trigrasp::hw::CommandSource",
                                               "no feasible force solution");
        case Withheld::OverLimit:
            //: The force (in newtons) a finger would have to apply exceeds the hand's limit for it.
            return QCoreApplication::translate("trigrasp::hw::CommandSource",
                                               "finger %1 would need %2 N, above its limit of %3 N")
                .arg(v.finger)
                .arg(v.valueN, 0, 'f', 3)
                .arg(v.limitN, 0, 'f', 3);
        case Withheld::NonFinite:
            return QCoreApplication::translate("trigrasp::hw::CommandSource",
                                               "the force solution is not finite");
        case Withheld::Settling:
            //: After the approach the fingers get no force until no fingertip moves any more.
            return QCoreApplication::translate("trigrasp::hw::CommandSource",
                                               "waiting for the fingertips to settle");
    }
    return {};
}

}  // namespace trigrasp::hw
