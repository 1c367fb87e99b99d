#pragma once
// The PCL baseline of the segmentation benches (bench_segment.cpp,
// bench_segquality.cpp), with the parameters of PCL's organized
// segmentation tutorial: average 3-D gradient normals (depth change factor
// 0.02, smoothing 10), planes of at least min_size inliers within 3
// degrees and 2 cm.

#include "cloud.hpp"

#include <pcl/features/integral_image_normal.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/organized_multi_plane_segmentation.h>

#include <cmath>
#include <cstdint>

namespace plocrl::bench {

inline pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const OrganizedCloud& cloud) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr out(
      new pcl::PointCloud<pcl::PointXYZ>(std::uint32_t(cloud.width), std::uint32_t(cloud.height)));
  out->is_dense = false;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Point& p = cloud.points[i];
    (*out)[i] = pcl::PointXYZ(p.x(), p.y(), p.z());
  }
  return out;
}

inline void set_tutorial_normals(pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal>& ne) {
  ne.setNormalEstimationMethod(ne.AVERAGE_3D_GRADIENT);
  ne.setMaxDepthChangeFactor(0.02f);
  ne.setNormalSmoothingSize(10.0f);
}

inline void set_tutorial_planes(pcl::OrganizedMultiPlaneSegmentation<pcl::PointXYZ, pcl::Normal, pcl::Label>& mps,
                                double min_size) {
  mps.setMinInliers(unsigned(std::ceil(min_size)));
  mps.setAngularThreshold(3.0 * 3.14159265358979 / 180.0);
  mps.setDistanceThreshold(0.02);
}

}  // namespace plocrl::bench
