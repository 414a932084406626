// After a run: the tables of component processes that were killed (-9) are still in their
// file mappings (dds/table.h). This merges their rows into <name>.csv, where the table of the
// component's last incarnation holds no row for that tick, and removes the leftovers. So a
// kill loses nothing its process had recorded.
#pragma once

#include <string>

namespace tether::launch {

// Leftovers are in spool_dir, the CSVs in run_dir. Returns how many leftover tables were
// recovered. Throws std::runtime_error on I/O errors.
int recover_tables(const std::string& run_dir, const std::string& spool_dir);

}  // namespace tether::launch
