#pragma once
// Spectral two-layer skin reflectance: (melanin fraction, hemoglobin fraction) -> diffuse albedo in
// linear sRGB (D65). This is the parameterisation that procedural skin maps (skin_maps.h) paint in:
// chromophore maps, not colours, so that expressions can change blood content and the colour
// follows physically.
//
// Model (all lengths in cm, absorption and scattering coefficients in 1/cm, wavelengths in nm):
//   epidermis  mu_a = Cm * (beta * mu_eumelanin + (1 - beta) * mu_pheomelanin) + (1 - Cm) * mu_base
//   dermis     mu_a = Ch * (gamma * mu_HbO2 + (1 - gamma) * mu_Hb) + (1 - Ch) * mu_base
//   both       mu_s' = a * (lambda / 500 nm)^-b
//   R(lambda) = T_epi^2 * R_d(alpha'_dermis),  T_epi = exp(-mu_a,epi * d_epi)
// R_d is the total diffuse reflectance of a semi-infinite medium under the dipole approximation
// (Jensen et al. 2001), alpha' = mu_s' / (mu_s' + mu_a); the thin epidermis is treated as an
// absorbing filter crossed once on the way in and once on the way out (its own scattering and
// reflectance are neglected: mu_s' d_epi ~ 1.5, so it mostly forward-transmits). This is the
// "transmittance squared over a dipole" simplification of the layered model of Donner & Jensen
// 2006, which uses multipoles per layer; Jimenez et al. 2010 precompute exactly this (Cm, Ch) ->
// colour mapping as a 2D table, as SkinAlbedoLut does here.
//
// Spectra are sampled at 400..700 nm every 10 nm (31 samples), integrated against the CIE 1931
// 2-degree observer in the analytic multi-lobe fit of Wyman, Sloan & Shirley 2013 under the CIE D65
// illuminant, then converted XYZ -> linear sRGB (IEC 61966-2-1 matrix). Because the band is
// truncated to 400-700 nm and the CMF is a fit, the integrated white differs from the tabulated D65
// white by about a percent; a von Kries (XYZ scaling) correction maps the integrated white onto the
// tabulated one so that a perfect reflector is exactly sRGB (1, 1, 1).
//
// Based on:
//   S. L. Jacques, "Optical properties of biological tissues: a review", Phys. Med. Biol. 58 (2013)
//     R37 -- melanin mu_a = 6.6e11 lambda^-3.33 /cm, baseline skin absorption, reduced scattering
//     power law (generic skin: a = 46.0 /cm, b = 1.421).
//   S. Prahl, "Tabulated molar extinction coefficient for hemoglobin in water", OMLC 1999 (compiled
//     from W. B. Gratzer and N. Kollias) -- oxy/deoxy-hemoglobin extinction, cm^-1/M.
//   H. W. Jensen, S. Marschner, M. Levoy, P. Hanrahan, "A practical model for subsurface light
//     transport", SIGGRAPH 2001 -- dipole R_d(alpha').
//   C. Donner, H. W. Jensen, "A spectral BSSRDF for shading human skin", EGSR 2006 -- two-layer
//     melanin/hemoglobin parameterisation, eu/pheomelanin, gamma = 0.75.
//   J. Jimenez, T. Scully, N. Barbosa, C. Donner, X. Alvarez, T. Vieira, P. Matts, V. Orvalho,
//     D. Gutierrez, T. Weyrich, "A practical appearance model for dynamic facial color", SIGGRAPH
//     Asia 2010 -- (melanin, hemoglobin) maps and a precomputed colour table.
//   C. Wyman, P.-P. Sloan, P. Shirley, "Simple analytic approximations to the CIE XYZ color matching
//     functions", JCGT 2(2) 2013.
//   Course notes (../shared/reference/digital-ira-course-notes.txt) lines 75 and 131-137: skin
//     colour changes with expression because blood content shifts.

#include <array>
#include <vector>

#include "ira/core/math.h"

namespace ira::face {

inline constexpr int kSkinSpectrumSamples = 31;       // 400, 410, ..., 700 nm
inline constexpr float kSkinSpectrumFirstNm = 400.0f;
inline constexpr float kSkinSpectrumStepNm = 10.0f;

// One value per wavelength kSkinSpectrumFirstNm + i * kSkinSpectrumStepNm.
using SkinSpectrum = std::array<float, kSkinSpectrumSamples>;

// Wavelength of sample i, nm.
inline float skinSpectrumWavelength(int i) { return kSkinSpectrumFirstNm + kSkinSpectrumStepNm * i; }

// Physical constants of the model; defaults from the papers above.
struct SkinSpectralParams {
  float epidermisThicknessCm = 0.01f;     // 0.1 mm, facial epidermis (cheek/forehead ~60-100 um,
                                          // Jacques 2013 uses 60 um). Donner & Jensen 2006 use
                                          // 0.25 mm, with which the same colour needs ~2.5x less
                                          // melanin and fair skin comes out too dark in blue.
  float eumelaninRatio = 1.0f;            // beta in [0,1]; 1 = eumelanin only (dark-brown), lower
                                          // adds pheomelanin (red-yellow, Donner & Jensen 2006)
  float oxygenSaturation = 0.75f;         // gamma in [0,1], fraction of hemoglobin oxygenated
  float bloodHemoglobinGPerL = 150.0f;    // hemoglobin in whole blood, g/L (Jacques 2013)
  float scatteringAtFiveHundredPerCm = 46.0f;  // a, reduced scattering at 500 nm, 1/cm (Jacques 2013)
  float scatteringPower = 1.421f;              // b (Jacques 2013, generic skin)
  float refractiveIndex = 1.4f;           // skin, for the dipole's internal reflection term
};

// --- Chromophores, 1/cm unless stated ----------------------------------------------------------
// Absorption coefficient of the interior of a melanosome (eumelanin), Jacques: 6.6e11 lambda^-3.33.
double eumelaninAbsorption(double lambdaNm);
// Pheomelanin, Donner & Jensen 2006: 2.9e15 lambda^-4.75 (their 2.9e14 /mm).
double pheomelaninAbsorption(double lambdaNm);
// Baseline absorption of bloodless, melanin-free skin: 0.0244 + 8.53 exp(-(lambda - 154) / 66.2).
double baselineSkinAbsorption(double lambdaNm);
// Molar extinction of oxy- and deoxy-hemoglobin, cm^-1/M (Prahl 1999 at 10 nm, linear in between,
// clamped outside 400-700 nm). Returns {HbO2, Hb}.
Vec2d hemoglobinMolarExtinction(double lambdaNm);
// Absorption of whole blood: ln(10) * e(lambda) * (g/L) / (64500 g/mol), mixed by saturation.
double bloodAbsorption(double lambdaNm, const SkinSpectralParams& params = {});
// mu_s' = a (lambda / 500)^-b.
double skinReducedScattering(double lambdaNm, const SkinSpectralParams& params = {});
// Dipole total diffuse reflectance of a semi-infinite medium (Jensen et al. 2001, eq. 5 integrated)
// for reduced albedo alphaPrime in [0,1] and relative index eta. Contract: alphaPrime in [0,1].
double dipoleDiffuseReflectance(double alphaPrime, double eta);

// --- Spectra and colour -------------------------------------------------------------------------
// Diffuse reflectance spectrum (each value in (0,1)) for melanin volume fraction `melanin` of the
// epidermis and blood volume fraction `hemoglobin` of the dermis. Contract: fractions in [0,1].
SkinSpectrum skinReflectanceSpectrum(float melanin, float hemoglobin,
                                     const SkinSpectralParams& params = {});

// CIE 1931 2-degree colour-matching functions (x-bar, y-bar, z-bar) at lambdaNm, Wyman et al. 2013
// multi-lobe piecewise-Gaussian fit.
Vec3d cieColorMatchingWyman2013(double lambdaNm);

// Relative spectral power of CIE D65 at sample i (tabulated, 100 at 560 nm).
double d65Spectrum(int i);

// XYZ of a reflectance spectrum under D65, normalised so that a perfect reflector has Y = 1, with
// no white correction (so the perfect reflector gives the integrated, not the tabulated, white).
Vec3d reflectanceToXyzUncorrected(const SkinSpectrum& reflectance);

// Linear sRGB (D65) of a reflectance spectrum under D65, white-corrected (header comment): a
// perfect reflector gives (1, 1, 1) to matrix precision (1e-4).
Vec3f reflectanceToLinearSrgb(const SkinSpectrum& reflectance);

// skinReflectanceSpectrum followed by reflectanceToLinearSrgb, clamped to [1e-4, 0.999]: very dark
// skin (melanin > ~0.3) has a spectrum whose sRGB blue is slightly negative (outside the gamut).
Vec3f skinAlbedoSpectral(float melanin, float hemoglobin, const SkinSpectralParams& params = {});

// Precomputed resolution x resolution table of skinAlbedoSpectral over melanin in
// [kMelaninMin, kMelaninMax] and hemoglobin in [kHemoglobinMin, kHemoglobinMax], bilinear lookup.
// The grid is uniform in sqrt((f - min) / (max - min)) along both axes, which puts more samples at
// the small fractions where typical skin lives and where colour changes fastest. Lookups clamp the
// inputs to the ranges. Build once (about 4096 spectra, a few ms) and share; lookups are
// thread-safe.
class SkinAlbedoLut {
 public:
  static constexpr float kMelaninMin = 0.001f;
  static constexpr float kMelaninMax = 0.5f;
  static constexpr float kHemoglobinMin = 0.001f;
  static constexpr float kHemoglobinMax = 0.1f;

  // Contract: resolution >= 2.
  explicit SkinAlbedoLut(int resolution = 64, const SkinSpectralParams& params = {});

  // Linear sRGB albedo (bilinear in the table).
  Vec3f lookup(float melanin, float hemoglobin) const;
  int resolution() const { return resolution_; }
  const SkinSpectralParams& params() const { return params_; }

 private:
  int resolution_;
  SkinSpectralParams params_;
  std::vector<Vec3f> table_;  // [hemoglobinIndex * resolution + melaninIndex]
};

// A process-wide table with default params and resolution 64, built on first use (thread-safe).
const SkinAlbedoLut& defaultSkinAlbedoLut();

}  // namespace ira::face
