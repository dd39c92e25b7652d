#pragma once
// Everything a plugin needs. A plugin includes this (or the parts) and nothing from the engine.
#include "cellmap/bind.hpp"
#include "cellmap/context.hpp"
#include "cellmap/data.hpp"
#include "cellmap/error.hpp"
#include "cellmap/node.hpp"
#include "cellmap/params.hpp"
#include "cellmap/plugin.hpp"
#include "cellmap/types.hpp"
#include "cellmap/version.hpp"
#include "cellmap/yaml_reader.hpp"
