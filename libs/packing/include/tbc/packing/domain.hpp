// Domains a packing fills: a rectangle of one material, layers bounded by curves y = f(x),
// or a label mask. Each says which label lies under a point and how much area is material.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tbc/core/packing.hpp"
#include "tbc/image/label_mask.hpp"

namespace tbc {

/// A region of the plane with a layer label at each point; the bounding box is [0, width] x [0, height].
class Domain {
 public:
  virtual ~Domain() = default;
  virtual double width() const = 0;
  virtual double height() const = 0;
  /// Layer label at (x, y) [m]; kPore where no material is.
  virtual std::uint8_t label_at(double x, double y) const = 0;
  /// Area that holds material (pores excluded) [m^2].
  virtual double material_area() const = 0;
  /// Share of the disc (x, y, r) carrying `label` (1 for uniform regions).
  virtual double label_purity(double x, double y, double r, std::uint8_t label) const;
  /// Whether interface_distance is known: interface curves, or a label mask where two different
  /// materials touch (pores and the domain edges are not interfaces).
  virtual bool has_interface_distance() const { return false; }
  /// Distance [m] from (x, y) to the nearest interface where it is below `reach`; otherwise some
  /// value >= reach. Only where has_interface_distance(); InputError otherwise.
  virtual double interface_distance(double x, double y, double reach) const;
  /// Domain record for the packing file (kind, description, bounds, area).
  virtual DomainInfo info() const = 0;
};

/// Mean thickness [m] of the layer `label` over the columns that hold it, sampled through label_at
/// (96 columns, 2048 rows); 0 if the domain has no such layer.
double mean_layer_thickness(const Domain& domain, std::uint8_t label);

/// A rectangle [0, width] x [0, height] of one material.
std::unique_ptr<Domain> make_rectangle_domain(double width, double height, std::uint8_t label = kBondCoat);

/// An interface curve y(x) = y0 + amplitude * cos(2 pi x / wavelength + phase) [m, rad].
struct InterfaceCurve {
  double y0 = 0, amplitude = 0, wavelength = 1, phase = 0;
  double y_at(double x) const;
  /// Distance [m] from (x, y) to the curve where it is below `reach`; otherwise some value >= reach.
  double distance(double x, double y, double reach) const;
  std::string describe() const;
};

/// Layers stacked bottom to top between the curves: labels.size() == curves.size() + 1.
std::unique_ptr<Domain> make_layered_domain(double width, double height, std::vector<InterfaceCurve> curves,
                                            std::vector<std::uint8_t> labels);

/// The reference TBC cell of docs/conventions (12 x 36 um, BC/TGO at 16 + 5 cos(2 pi x/12) um,
/// TGO 5 um thick, TC above).
std::unique_ptr<Domain> make_reference_cell_domain();

/// A label mask; width and height from its pixel size. Its interface distance is the mask's
/// InterfaceDistanceField (tbc/image/label_mask.hpp: within half a pixel), built on first use.
std::unique_ptr<Domain> make_mask_domain(LabelMask mask);

/// Parses "Y0:AMPLITUDE:WAVELENGTH[:PHASE]" (metres, radians); InputError naming `flag` on error.
InterfaceCurve parse_interface_curve(const std::string& text, const std::string& flag);

}  // namespace tbc
