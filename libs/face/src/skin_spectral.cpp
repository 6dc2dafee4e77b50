#include "ira/face/skin_spectral.h"

#include <algorithm>
#include <cmath>

#include "ira/core/check.h"

namespace ira::face {
namespace {

// Prahl 1999, molar extinction coefficient (cm^-1/M) at 400..700 nm every 10 nm: {HbO2, Hb}.
// Typed from the OMLC table (values as published there). The Soret peaks (HbO2 414 nm, Hb 433 nm)
// and the Q-band peaks (HbO2 542/576 nm, Hb 555 nm) fall between samples, so the 10 nm grid
// under-resolves them a little; the colour integral is insensitive to that.
constexpr double kHemoglobinTable[kSkinSpectrumSamples][2] = {
    {266232.0, 223296.0},   // 400
    {466816.0, 303956.0},   // 410
    {480360.0, 407560.0},   // 420
    {214120.0, 528600.0},   // 430
    {103292.0, 413280.0},   // 440
    {62816.0, 103292.0},    // 450
    {44480.0, 23388.8},     // 460
    {33209.2, 16156.4},     // 470
    {26629.2, 14550.0},     // 480
    {23684.4, 16684.0},     // 490
    {20932.8, 20035.2},     // 500
    {20035.2, 25773.6},     // 510
    {24202.4, 31589.6},     // 520
    {39956.8, 39036.4},     // 530
    {53236.0, 46592.0},     // 540
    {43016.0, 53412.0},     // 550
    {32613.2, 53788.0},     // 560
    {44496.0, 45072.0},     // 570
    {50104.0, 37020.0},     // 580
    {14400.8, 28324.4},     // 590
    {3200.0, 14677.2},      // 600
    {1506.0, 9443.6},       // 610
    {942.0, 6509.6},        // 620
    {610.0, 5148.8},        // 630
    {442.0, 4345.2},        // 640
    {368.0, 3750.12},       // 650
    {319.6, 3226.56},       // 660
    {294.0, 2795.12},       // 670
    {277.6, 2407.92},       // 680
    {276.0, 2051.96},       // 690
    {290.0, 1794.28},       // 700
};

// CIE D65 relative spectral power, 400..700 nm every 10 nm (CIE 15:2004 table).
constexpr double kD65[kSkinSpectrumSamples] = {
    82.7549, 91.4860, 93.4318, 86.6823, 104.865, 117.008, 117.812, 114.861,
    115.923, 108.811, 109.354, 107.802, 104.790, 107.689, 104.405, 104.046,
    100.000, 96.3342, 95.7880, 88.6856, 90.0062, 89.5991, 87.6987, 83.2886,
    83.6992, 80.0268, 80.2146, 82.2778, 78.2842, 69.7213, 71.6091};

// Tabulated D65 white (Y = 1), the target of the von Kries correction.
const Vec3d kD65White(0.95047, 1.0, 1.08883);

double piecewiseGaussian(double x, double mu, double sigmaLow, double sigmaHigh) {
  const double t = (x - mu) / (x < mu ? sigmaLow : sigmaHigh);
  return std::exp(-0.5 * t * t);
}

struct ColorTables {
  std::array<Vec3d, kSkinSpectrumSamples> weights;  // D65 * CMF, normalised to white Y = 1
  Vec3d integratedWhite;
  Mat3d xyzToSrgbCorrected;  // sRGB matrix * diag(tabulated white / integrated white)
};

const ColorTables& colorTables() {
  static const ColorTables tables = [] {
    ColorTables t;
    Vec3d sum = Vec3d::Zero();
    for (int i = 0; i < kSkinSpectrumSamples; ++i) {
      t.weights[i] = kD65[i] * cieColorMatchingWyman2013(skinSpectrumWavelength(i));
      sum += t.weights[i];
    }
    for (auto& w : t.weights) w /= sum.y();
    t.integratedWhite = sum / sum.y();
    Mat3d srgb;
    srgb << 3.2404542, -1.5371385, -0.4985314,  //
        -0.9692660, 1.8760108, 0.0415560,        //
        0.0556434, -0.2040259, 1.0572252;
    t.xyzToSrgbCorrected = srgb * kD65White.cwiseQuotient(t.integratedWhite).asDiagonal();
    return t;
  }();
  return tables;
}

float sqrtGridCoordinate(float value, float lo, float hi, int resolution) {
  const float t = std::clamp((value - lo) / (hi - lo), 0.0f, 1.0f);
  return std::sqrt(t) * static_cast<float>(resolution - 1);
}

}  // namespace

double eumelaninAbsorption(double lambdaNm) { return 6.6e11 * std::pow(lambdaNm, -3.33); }

double pheomelaninAbsorption(double lambdaNm) { return 2.9e15 * std::pow(lambdaNm, -4.75); }

double baselineSkinAbsorption(double lambdaNm) {
  return 0.0244 + 8.53 * std::exp(-(lambdaNm - 154.0) / 66.2);
}

Vec2d hemoglobinMolarExtinction(double lambdaNm) {
  const double s = std::clamp((lambdaNm - kSkinSpectrumFirstNm) / kSkinSpectrumStepNm, 0.0,
                              static_cast<double>(kSkinSpectrumSamples - 1));
  const int i0 = std::min(static_cast<int>(s), kSkinSpectrumSamples - 2);
  const double f = s - i0;
  return {kHemoglobinTable[i0][0] * (1 - f) + kHemoglobinTable[i0 + 1][0] * f,
          kHemoglobinTable[i0][1] * (1 - f) + kHemoglobinTable[i0 + 1][1] * f};
}

double bloodAbsorption(double lambdaNm, const SkinSpectralParams& params) {
  const Vec2d e = hemoglobinMolarExtinction(lambdaNm);
  const double molar = params.bloodHemoglobinGPerL / 64500.0;  // mol/L
  const double g = params.oxygenSaturation;
  return std::log(10.0) * molar * (g * e[0] + (1.0 - g) * e[1]);
}

double skinReducedScattering(double lambdaNm, const SkinSpectralParams& params) {
  return params.scatteringAtFiveHundredPerCm * std::pow(lambdaNm / 500.0, -params.scatteringPower);
}

double dipoleDiffuseReflectance(double alphaPrime, double eta) {
  IRA_CHECK(alphaPrime >= 0.0 && alphaPrime <= 1.0, "reduced albedo must be in [0,1]");
  const double fdr = -1.440 / (eta * eta) + 0.710 / eta + 0.668 + 0.0636 * eta;
  const double a = (1.0 + fdr) / (1.0 - fdr);
  const double s = std::sqrt(3.0 * (1.0 - alphaPrime));
  return 0.5 * alphaPrime * (1.0 + std::exp(-4.0 / 3.0 * a * s)) * std::exp(-s);
}

SkinSpectrum skinReflectanceSpectrum(float melanin, float hemoglobin,
                                     const SkinSpectralParams& params) {
  IRA_CHECK(melanin >= 0.0f && melanin <= 1.0f, "melanin fraction must be in [0,1]");
  IRA_CHECK(hemoglobin >= 0.0f && hemoglobin <= 1.0f, "hemoglobin fraction must be in [0,1]");
  SkinSpectrum r{};
  const double beta = params.eumelaninRatio;
  for (int i = 0; i < kSkinSpectrumSamples; ++i) {
    const double l = skinSpectrumWavelength(i);
    const double base = baselineSkinAbsorption(l);
    const double mel = beta * eumelaninAbsorption(l) + (1.0 - beta) * pheomelaninAbsorption(l);
    const double muEpi = melanin * mel + (1.0 - melanin) * base;
    const double muDerm = hemoglobin * bloodAbsorption(l, params) + (1.0 - hemoglobin) * base;
    const double mus = skinReducedScattering(l, params);
    const double rd = dipoleDiffuseReflectance(mus / (mus + muDerm), params.refractiveIndex);
    const double t = std::exp(-muEpi * params.epidermisThicknessCm);
    r[i] = static_cast<float>(t * t * rd);
  }
  return r;
}

Vec3d cieColorMatchingWyman2013(double l) {
  const double x = 1.056 * piecewiseGaussian(l, 599.8, 37.9, 31.0) +
                   0.362 * piecewiseGaussian(l, 442.0, 16.0, 26.7) -
                   0.065 * piecewiseGaussian(l, 501.1, 20.4, 26.2);
  const double y = 0.821 * piecewiseGaussian(l, 568.8, 46.9, 40.5) +
                   0.286 * piecewiseGaussian(l, 530.9, 16.3, 31.1);
  const double z = 1.217 * piecewiseGaussian(l, 437.0, 11.8, 36.0) +
                   0.681 * piecewiseGaussian(l, 459.0, 26.0, 13.8);
  return {x, y, z};
}

double d65Spectrum(int i) {
  IRA_CHECK(i >= 0 && i < kSkinSpectrumSamples, "D65 sample index out of range");
  return kD65[i];
}

Vec3d reflectanceToXyzUncorrected(const SkinSpectrum& reflectance) {
  const ColorTables& t = colorTables();
  Vec3d xyz = Vec3d::Zero();
  for (int i = 0; i < kSkinSpectrumSamples; ++i) xyz += reflectance[i] * t.weights[i];
  return xyz;
}

Vec3f reflectanceToLinearSrgb(const SkinSpectrum& reflectance) {
  return (colorTables().xyzToSrgbCorrected * reflectanceToXyzUncorrected(reflectance)).cast<float>();
}

Vec3f skinAlbedoSpectral(float melanin, float hemoglobin, const SkinSpectralParams& params) {
  return reflectanceToLinearSrgb(skinReflectanceSpectrum(melanin, hemoglobin, params))
      .cwiseMax(1e-4f)
      .cwiseMin(0.999f);
}

SkinAlbedoLut::SkinAlbedoLut(int resolution, const SkinSpectralParams& params)
    : resolution_(resolution), params_(params) {
  IRA_CHECK(resolution >= 2, "SkinAlbedoLut resolution must be >= 2");
  table_.resize(static_cast<std::size_t>(resolution) * resolution);
  const auto value = [&](int k, float lo, float hi) {
    const float t = static_cast<float>(k) / static_cast<float>(resolution - 1);
    return lo + (hi - lo) * t * t;  // inverse of sqrtGridCoordinate
  };
  for (int j = 0; j < resolution; ++j) {
    const float hb = value(j, kHemoglobinMin, kHemoglobinMax);
    for (int i = 0; i < resolution; ++i) {
      table_[static_cast<std::size_t>(j) * resolution + i] =
          skinAlbedoSpectral(value(i, kMelaninMin, kMelaninMax), hb, params);
    }
  }
}

Vec3f SkinAlbedoLut::lookup(float melanin, float hemoglobin) const {
  const float x = sqrtGridCoordinate(melanin, kMelaninMin, kMelaninMax, resolution_);
  const float y = sqrtGridCoordinate(hemoglobin, kHemoglobinMin, kHemoglobinMax, resolution_);
  const int x0 = std::min(static_cast<int>(x), resolution_ - 2);
  const int y0 = std::min(static_cast<int>(y), resolution_ - 2);
  const float fx = x - static_cast<float>(x0), fy = y - static_cast<float>(y0);
  const auto at = [&](int i, int j) { return table_[static_cast<std::size_t>(j) * resolution_ + i]; };
  return (at(x0, y0) * (1 - fx) + at(x0 + 1, y0) * fx) * (1 - fy) +
         (at(x0, y0 + 1) * (1 - fx) + at(x0 + 1, y0 + 1) * fx) * fy;
}

const SkinAlbedoLut& defaultSkinAlbedoLut() {
  static const SkinAlbedoLut lut(64);
  return lut;
}

}  // namespace ira::face
