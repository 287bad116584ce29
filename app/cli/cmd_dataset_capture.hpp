#pragma once
#include <QStringList>

namespace parkbot::cli {
/// parkbot dataset capture --link URL --label trash|no-trash|off [--every N] [--seconds S] [--keep] [--json]
int datasetCapture(const QStringList& args);
/// parkbot dataset split CAPTURE OUT [--seed S] [--block-s S] [--guard-s S] [--replace] [--json]
int datasetSplit(const QStringList& args);
} // namespace parkbot::cli
