#pragma once
// parkbot sim textures SRC OUT: the simulator's grass atlas cut from labelled photos.

#include <QStringList>

namespace parkbot::cli {

int simTextures(const QStringList& args);

} // namespace parkbot::cli
