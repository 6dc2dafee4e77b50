#include "ira/face/skin_spectral.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ira::face {
namespace {

SkinSpectrum constantSpectrum(float v) {
  SkinSpectrum s;
  s.fill(v);
  return s;
}

TEST(SkinSpectral, PerfectReflectorIsSrgbWhite) {
  const Vec3f white = reflectanceToLinearSrgb(constantSpectrum(1.0f));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(white[c], 1.0f, 0.01f) << c;
  const Vec3f grey = reflectanceToLinearSrgb(constantSpectrum(0.18f));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(grey[c], 0.18f, 0.002f) << c;
}

TEST(SkinSpectral, CmfFitIntegratesToD65White) {
  // The Wyman 2013 fit over 400-700 nm at 10 nm, without the white correction, must already land
  // within a few percent of the tabulated D65 white (0.9505, 1, 1.0888) -- it would not if a lobe
  // or a D65 value were mistyped.
  const Vec3d xyz = reflectanceToXyzUncorrected(constantSpectrum(1.0f));
  EXPECT_NEAR(xyz.y(), 1.0, 1e-9);
  EXPECT_NEAR(xyz.x() / 0.95047, 1.0, 0.03);
  EXPECT_NEAR(xyz.z() / 1.08883, 1.0, 0.03);
  // The fit's peaks: y-bar ~1 near 555 nm, x-bar ~1.06 near 600, z-bar ~1.78 near 445.
  EXPECT_NEAR(cieColorMatchingWyman2013(555.0).y(), 1.0, 0.03);
  EXPECT_NEAR(cieColorMatchingWyman2013(600.0).x(), 1.06, 0.03);
  EXPECT_NEAR(cieColorMatchingWyman2013(445.0).z(), 1.78, 0.06);
}

TEST(SkinSpectral, ChromophoreSpectraHaveKnownShape) {
  // Jacques: melanosome mu_a ~ 230 /cm at 694 nm (ruby laser).
  EXPECT_NEAR(eumelaninAbsorption(694.0), 230.0, 15.0);
  // Hemoglobin: Soret band far above the Q bands, which are far above the red.
  const Vec2d e420 = hemoglobinMolarExtinction(420.0), e540 = hemoglobinMolarExtinction(540.0),
              e650 = hemoglobinMolarExtinction(650.0);
  EXPECT_GT(e420[0], 5 * e540[0]);
  EXPECT_GT(e540[0], 100 * e650[0]);
  // Deoxy absorbs more than oxy in the red (why venous blood is darker).
  EXPECT_GT(e650[1], 5 * e650[0]);
  // Scattering falls with wavelength.
  EXPECT_GT(skinReducedScattering(450.0), skinReducedScattering(650.0));
  EXPECT_NEAR(skinReducedScattering(500.0), 46.0, 1e-9);
  // Dipole: no absorption reflects most; heavy absorption reflects little.
  EXPECT_GT(dipoleDiffuseReflectance(1.0, 1.4), 0.8);
  EXPECT_LT(dipoleDiffuseReflectance(0.5, 1.4), 0.1);
  EXPECT_LT(dipoleDiffuseReflectance(0.9, 1.4), dipoleDiffuseReflectance(0.99, 1.4));
}

TEST(SkinSpectral, AlbedoIsInUnitIntervalOverTheTable) {
  for (float m : {0.001f, 0.01f, 0.05f, 0.2f, 0.5f}) {
    for (float h : {0.001f, 0.01f, 0.05f, 0.1f}) {
      const Vec3f a = skinAlbedoSpectral(m, h);
      for (int c = 0; c < 3; ++c) {
        EXPECT_GT(a[c], 0.0f) << m << " " << h;
        EXPECT_LT(a[c], 1.0f) << m << " " << h;
      }
    }
  }
}

TEST(SkinSpectral, MoreMelaninIsDarkerAndWarmer) {
  Vec3f previous = skinAlbedoSpectral(0.005f, 0.02f);
  for (float m : {0.02f, 0.06f, 0.15f, 0.3f}) {
    const Vec3f a = skinAlbedoSpectral(m, 0.02f);
    for (int c = 0; c < 3; ++c) EXPECT_LT(a[c], previous[c]) << m;
    EXPECT_GT(a.x() / a.z(), previous.x() / previous.z()) << m;
    previous = a;
  }
}

TEST(SkinSpectral, MoreHemoglobinIsRedder) {
  Vec3f previous = skinAlbedoSpectral(0.03f, 0.002f);
  for (float h : {0.01f, 0.03f, 0.06f, 0.1f}) {
    const Vec3f a = skinAlbedoSpectral(0.03f, h);
    EXPECT_GT(a.x() / a.y(), previous.x() / previous.y()) << h;
    EXPECT_LT(a.y(), previous.y()) << h;  // green is absorbed by the Q bands
    previous = a;
  }
}

TEST(SkinSpectral, FairAndMediumSkinMatchPublishedReflectanceRange) {
  // Published diffuse reflectance of fair to medium skin (e.g. the course notes' chart, lines
  // 1961-2000; Jacques' and Donner & Jensen's measured spectra): roughly 0.3-0.65 in the red,
  // lower in green, lowest in blue. Orderings and broad ranges only.
  for (float m : {0.01f, 0.03f, 0.06f}) {
    const SkinSpectrum r = skinReflectanceSpectrum(m, 0.02f);
    EXPECT_GT(r[26], 0.25f) << m;  // 660 nm
    EXPECT_LT(r[26], 0.7f) << m;
    EXPECT_GT(r[26], r[15]) << m;  // red > green (550)
    EXPECT_GT(r[15], r[5]) << m;   // green > blue (450)
    // The hemoglobin "W" between 540 and 580 nm: 560 is a local maximum of reflectance.
    const Vec3f a = skinAlbedoSpectral(m, 0.02f);
    EXPECT_GT(a.x(), a.y());
    EXPECT_GT(a.y(), a.z());
    EXPECT_GT(a.x(), 0.2f);
    EXPECT_LT(a.x(), 0.65f);
  }
}

TEST(SkinSpectral, LutMatchesDirectEvaluation) {
  const SkinAlbedoLut& lut = defaultSkinAlbedoLut();
  float worst = 0.0f;
  for (float m = 0.002f; m < 0.5f; m *= 1.37f) {
    for (float h = 0.002f; h < 0.1f; h *= 1.41f) {
      const Vec3f d = skinAlbedoSpectral(m, h);
      worst = std::max(worst, (lut.lookup(m, h) - d).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(worst, 0.01f);
  // Clamped outside the range.
  EXPECT_TRUE(lut.lookup(-1.0f, 5.0f).isApprox(lut.lookup(SkinAlbedoLut::kMelaninMin,
                                                          SkinAlbedoLut::kHemoglobinMax)));
}

TEST(SkinSpectral, PrintsTypicalAlbedos) {
  for (float m : {0.01f, 0.03f, 0.06f, 0.15f, 0.3f}) {
    const Vec3f a = skinAlbedoSpectral(m, 0.02f);
    std::printf("melanin %.3f hb 0.02 -> albedo %.3f %.3f %.3f\n", m, a.x(), a.y(), a.z());
  }
  const Vec3d w = reflectanceToXyzUncorrected(constantSpectrum(1.0f));
  std::printf("integrated white XYZ %.4f %.4f %.4f\n", w.x(), w.y(), w.z());
}

}  // namespace
}  // namespace ira::face
