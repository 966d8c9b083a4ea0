// The host's long steps (a Gray-Scott texture being made) shown on the
// terminal, through the hook the host code reports to (host/stop.hpp).
#pragma once

namespace rs {

// Sets host_progress to a display: one Progress line (progress.hpp) per
// step, "[gray_scott] 1200/2048 steps  58%  ...", on stderr when it is a
// terminal and the step lasts more than a moment; nothing otherwise.
void show_host_progress();

}  // namespace rs
