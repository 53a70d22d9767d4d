#pragma once

#include <QLoggingCategory>

// The acquisition area's log category, turmell.acquisition: transports, the simulated device,
// recorder and replay, the capture trigger and the pipeline.
namespace turmell::acquisition {

const QLoggingCategory& lcAcquisition();

}  // namespace turmell::acquisition
