#pragma once
// Every data type the framework ships. A plugin may define more (derive from Data, CELLMAP_DATA_TYPE, register).
#include "cellmap/types/cloud.hpp"
#include "cellmap/types/depth.hpp"
#include "cellmap/types/edits.hpp"
#include "cellmap/types/mesh.hpp"
#include "cellmap/types/metrics.hpp"
#include "cellmap/types/occupancy.hpp"
#include "cellmap/types/robot.hpp"
#include "cellmap/types/scans.hpp"
#include "cellmap/types/transform.hpp"
#include "cellmap/types/zones.hpp"
