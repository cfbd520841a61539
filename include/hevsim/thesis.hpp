#pragma once
/// @file
/// The thesis's hand-written powertrains and rule sets (Kellermeyer, WVU
/// 1998): the conventional, series, battery EV, parallel and power-split
/// classes that reproduce the printed program, kept to compare with the
/// thesis's numbers. Not part of <hevsim/hevsim.hpp>; the default vehicles
/// are compositions of parts (powertrains/, parts/).
#include <hevsim/thesis/conventional.hpp>
#include <hevsim/thesis/electric.hpp>
#include <hevsim/thesis/electric_bus.hpp>
#include <hevsim/thesis/hybrid_base.hpp>
#include <hevsim/thesis/parallel.hpp>
#include <hevsim/thesis/power_split.hpp>
#include <hevsim/thesis/series.hpp>
