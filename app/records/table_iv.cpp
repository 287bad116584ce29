#include "parkbot/records/rows.hpp"

#include <algorithm>

namespace parkbot::records {

TableIv tableIvFromTruth(const GroundTruthRow& t)
{
    TableIv f;
    f.items = t.itemsTotal;
    f.drivenOver = t.drivenOver;
    f.detected = t.detected;
    f.pickedOfDetected = t.pickedOfDetected;
    f.removedOutsideChain = std::max(0, t.itemsCollected - t.pickedOfDetected);
    f.falseDetections = t.falseDetections;
    f.distractorsPicked = t.distractorsPicked;
    if (t.itemsTotal > 0) {
        f.navigation = double(t.drivenOver) / t.itemsTotal;
        f.detection = t.drivenOver ? double(t.detected) / t.drivenOver : 0.0;
        f.pickup = t.detected ? double(t.pickedOfDetected) / t.detected : 0.0;
        f.total = double(t.pickedOfDetected) / t.itemsTotal;
    }
    return f;
}

} // namespace parkbot::records
