#pragma once
// Depth sensor models for the scene simulator: an ideal ray-cast
// image (raycast.hpp) becomes what a Kinect or a SwissRanger SR3000 would
// deliver, as a 16-bit depth image in millimetres (0 = no reading) and the
// matching 16-bit label image (encode_label).
//
// Labels keep the geometric truth: a pixel whose reading is dropped keeps
// the label of the surface its ray hits (its depth is 0, so a consumer that
// looks only at readings ignores it). A mixed (flying) pixel of the SR3000
// belongs to no surface and gets label 0.
//
// Every parameter below names its source; "ours" marks our own choices.

#include "raycast.hpp"

#include <opencv2/core.hpp>

#include <cstdint>

namespace plocrl {

struct KinectNoiseModel {
  // Axial noise, Nguyen, Izadi & Lovell 2012 ("Modeling Kinect sensor noise
  // for improved 3D reconstruction and tracking", 3DIMPVT), eq. for sigma_z:
  //   sigma_z(z, theta) = 0.0012 + 0.0019 (z - 0.4)^2
  //                       + 0.0001 / sqrt(z) * theta^2 / (pi/2 - theta)^2   [m]
  // Khoshelham & Elberink 2012 (Sensors 12(2):1437) find the same quadratic
  // growth of the random error with distance (from a few mm at 1 m to
  // about 4 cm at 5 m).
  double sigma_base_m = 0.0012;
  double sigma_quadratic_per_m = 0.0019;
  double sigma_offset_m = 0.4;
  double sigma_angle_m = 0.0001;
  // Spatial texture of that noise (ours, fitted to a real Kinect plane).
  // The Kinect finds disparity by block matching the projected pattern
  // over a window, so neighbouring pixels share much of their error: a
  // plane comes out as terraces of quantized depth, not salt and pepper.
  // Part of Nguyen et al.'s sigma is also smooth, frame-wide distortion
  // (Herrera, Kannala & Heikkila 2012, "Joint depth and color camera
  // calibration with distortion correction", IEEE PAMI 34(10), model such a
  // spatially smooth disparity distortion). So the noise is the sum of two unit-variance
  // fields, white noise smoothed by Gaussians of high_frequency_px and
  // low_frequency_px pixels, weighted a and sqrt(1 - a^2) with
  // a = high_frequency_share: the per-pixel sigma stays Nguyen et al.'s.
  // Fit (bench/bench_segquality.cpp prints it): the desk of
  // shared/data/uw-scenes/table_1 frame 60 (0.8 m, 61 degrees incidence)
  // has one-pixel level spikes (z[c-1] == z[c+1] != z[c]) at 1.7 percent
  // of its pixels, normals (normals.hpp defaults) within a median 5.0 and
  // a 90th percentile 9.1 degrees of its plane, and an RMS of 1.3 mm about
  // it; the same pixels simulated give 1.4 percent, 4.1 and 8.5 degrees
  // with a = 0.5 and 1.5 px, against 17 percent spikes for white noise and
  // 8.1 / 17.2 degrees when all of sigma is high-frequency.
  double high_frequency_share = 0.5;
  double high_frequency_px = 1.5;
  double low_frequency_px = 40;
  // Depth quantization: the Kinect reports disparity in 1/8 pixel units
  // (Konolige & Mihelich, "Technical description of Kinect calibration",
  // ROS wiki kinect_calibration/technical), so depth z = f b / d comes in
  // steps dz = z^2 q / (f b): about 2.9 mm at 1 m and 2.6 cm at 3 m.
  // f: the IR camera's focal length, about 580 px (the order of the
  // calibrated values in Khoshelham & Elberink 2012 and Konolige &
  // Mihelich); b: the projector-camera baseline, 7.5 cm (both). Check:
  // the step at 5 m is 7.2 cm, Khoshelham & Elberink's "depth resolution
  // of 7 cm at the maximum range of 5 m".
  // Ours: the noise above is applied first, then the quantization, although
  // Nguyen et al.'s measured sigma already contains some of it.
  double focal_px = 580;
  double baseline_m = 0.075;
  double disparity_step_px = 0.125;
  // Operating range: no readings nearer than 0.5 m; Khoshelham & Elberink
  // measured out to 5 m (ours: nothing beyond 5 m).
  double min_range_m = 0.5, max_range_m = 5.0;
  // Grazing angles: no reading at incidence beyond about 75-80 degrees
  // (Nguyen et al. 2012 could not measure past about 70-80 degrees; ours:
  // the chance of a dropout rises linearly from 0 at 75 to 1 at 80 degrees).
  double grazing_start_deg = 75, grazing_end_deg = 80;
  // Projector shadows (raycast's projector_shadows, baseline as above):
  // shadowed pixels have no reading.
  bool shadows = true;
  // Depth edges: the correlation window straddling a depth jump often
  // fails to match (Andersen et al. 2012, "Kinect depth sensor evaluation
  // for computer vision applications", Aarhus University). Ours: a pixel next to a jump of more than
  // edge_jump_fraction * z to a 4-neighbour (or next to no hit at all)
  // loses its reading with probability edge_dropout.
  double edge_jump_fraction = 0.04;
  double edge_dropout = 0.5;
};

// sigma_z of Nguyen et al. at depth z metres and incidence angle in degrees
// (the angle term is capped at 85 degrees).
double kinect_axial_sigma(const KinectNoiseModel& model, double z, double incidence_deg);
// The quantization step dz = z^2 q / (f b) at depth z, metres.
double kinect_depth_step(const KinectNoiseModel& model, double z);
// The standard deviation of (reading - true depth) the model gives at depth
// z: axial noise, then quantization and whole millimetres, each rounding
// taken as a uniform error of its step (variance step^2 / 12).
double kinect_expected_error_sd(const KinectNoiseModel& model, double z, double incidence_deg);

struct Sr3000NoiseModel {
  // Axial noise (ours, within published magnitudes): sigma = sigma_per_m *
  // z / sqrt(cos theta). Time-of-flight precision is limited by photon shot
  // noise, sigma ~ 1 / sqrt(amplitude) (Lange & Seitz 2001, IEEE J. Quantum
  // Electronics 37(3):390), and the returned amplitude falls as cos theta /
  // z^2, hence linear in z. Magnitude: 0.5 percent of range, 1 cm at 2 m,
  // of the order Kahlmann, Remondino & Ingensand 2006 (ISPRS Commission V
  // symposium, "Calibration for increased accuracy of the range imaging
  // camera SwissRanger") measured on an SR-3000.
  // Independent from pixel to pixel: each ToF pixel demodulates its own
  // light (no correlation window as in the Kinect).
  double sigma_per_m = 0.005;
  // Modulation 20 MHz: non-ambiguity range c / (2 f) = 7.5 m (MESA SR3000
  // data sheet); the scenes stay inside it, readings beyond are dropped.
  double modulation_range_m = 7.5;
  double min_range_m = 0.3;
  // Grazing angles (ours): the amplitude vanishes; dropout ramps from 0 at
  // 80 to 1 at 87 degrees.
  double grazing_start_deg = 80, grazing_end_deg = 87;
  // Mixed ("flying") pixels: a pixel on a depth edge sums the modulated
  // light of the foreground and the background surface, and its phase lies
  // between theirs (Foix, Alenya & Torras 2011, "Lock-in time-of-flight
  // (ToF) cameras: a survey", IEEE Sensors Journal 11(9)). Ours:
  // a pixel next to a jump of more than edge_jump_fraction * z to a
  // 4-neighbour with a hit takes a fraction of that neighbour's surface,
  // uniform in (0, max_mixing), weighted by amplitude 1 / z^2, summed as
  // phasors at the modulation frequency.
  double edge_jump_fraction = 0.04;
  double max_mixing = 0.5;
};

double sr3000_axial_sigma(const Sr3000NoiseModel& model, double z, double incidence_deg);

struct SensorFrame {
  cv::Mat depth_mm;  // CV_16UC1, millimetres, 0 = no reading
  cv::Mat labels;    // CV_16UC1, encode_label(object, surface)
};

enum class SensorKind { kinect, sr3000 };
// kinect and xtion (same PrimeSense design) -> kinect; sr3000 -> sr3000.
// Throws std::invalid_argument for other camera names.
SensorKind sensor_for_camera(const CameraModel& camera);

// The ideal frame: exact depth rounded to whole millimetres, every hit a reading.
SensorFrame ideal_frame(const RaycastImage& image);
// image must come from raycast with projector_shadows when model.shadows
// (otherwise no pixel is in shadow). Same image, model and seed give the
// same frame, byte for byte.
SensorFrame apply_kinect_noise(const RaycastImage& image, const KinectNoiseModel& model, std::uint32_t seed);
SensorFrame apply_sr3000_noise(const RaycastImage& image, const Sr3000NoiseModel& model, std::uint32_t seed);

}  // namespace plocrl
