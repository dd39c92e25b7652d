cellmap: 1
description: Every robot of the corpus in tests/data/robots loaded through robot.model, collision and visual geometry (the sampled surface of each the same as its robot output, so the figures are that geometry's).
params:
  robots: ../../../../tests/data/robots
nodes:
  - id: kr5_collision
    type: robot.model
    params: {urdf: "${robots}/kuka-kr5-dart/kr5_sixx_r650.urdf", geometry: collision, surface: collision, use_ros_package_path: false, density: 100}
  - id: kr5_visual
    type: robot.model
    params: {urdf: "${robots}/kuka-kr5-dart/kr5_sixx_r650.urdf", geometry: visual, use_ros_package_path: false, density: 100}
  - id: iiwa_collision
    type: robot.model
    params: {urdf: "${robots}/kuka-iiwa-bullet/model.urdf", geometry: collision, surface: collision, use_ros_package_path: false, density: 100}
  - id: iiwa_visual
    type: robot.model
    params: {urdf: "${robots}/kuka-iiwa-bullet/model.urdf", geometry: visual, use_ros_package_path: false, density: 100}
  - id: lwr_collision
    type: robot.model
    params: {urdf: "${robots}/kuka-lwr-bullet/kuka.urdf", geometry: collision, surface: collision, use_ros_package_path: false, density: 100}
  - id: lwr_visual
    type: robot.model
    params: {urdf: "${robots}/kuka-lwr-bullet/kuka.urdf", geometry: visual, use_ros_package_path: false, density: 100}
  - id: xarm6_collision
    type: robot.model
    params: {urdf: "${robots}/xarm6-pybullet/xarm6_robot.urdf", geometry: collision, surface: collision, packages: {xarm_description: "${robots}/xarm6-pybullet/xarm_description"}, use_ros_package_path: false, density: 100}
  - id: xarm6_visual
    type: robot.model
    params: {urdf: "${robots}/xarm6-pybullet/xarm6_robot.urdf", geometry: visual, packages: {xarm_description: "${robots}/xarm6-pybullet/xarm_description"}, use_ros_package_path: false, density: 100}
  - id: irb2400_collision
    type: robot.model
    params: {urdf: "${robots}/abb-irb2400/abb_irb2400_support/urdf/irb2400.urdf", geometry: collision, surface: collision, packages: {abb_irb2400_support: "${robots}/abb-irb2400/abb_irb2400_support"}, use_ros_package_path: false, density: 100}
  - id: irb2400_visual
    type: robot.model
    params: {urdf: "${robots}/abb-irb2400/abb_irb2400_support/urdf/irb2400.urdf", geometry: visual, packages: {abb_irb2400_support: "${robots}/abb-irb2400/abb_irb2400_support"}, use_ros_package_path: false, density: 100}
  - id: kr16_collision
    type: robot.model
    params: {urdf: "${robots}/kuka-kr16-2/kuka_kr16_support/urdf/kr16_2.urdf", geometry: collision, surface: collision, packages: {kuka_kr16_support: "${robots}/kuka-kr16-2/kuka_kr16_support"}, use_ros_package_path: false, density: 100}
  - id: kr16_visual
    type: robot.model
    params: {urdf: "${robots}/kuka-kr16-2/kuka_kr16_support/urdf/kr16_2.urdf", geometry: visual, packages: {kuka_kr16_support: "${robots}/kuka-kr16-2/kuka_kr16_support"}, use_ros_package_path: false, density: 100}
  - id: mh5_collision
    type: robot.model
    params: {urdf: "${robots}/motoman-mh5/motoman_mh5_support/urdf/mh5.urdf", geometry: collision, surface: collision, packages: {motoman_mh5_support: "${robots}/motoman-mh5/motoman_mh5_support"}, use_ros_package_path: false, density: 100}
  - id: mh5_visual
    type: robot.model
    params: {urdf: "${robots}/motoman-mh5/motoman_mh5_support/urdf/mh5.urdf", geometry: visual, packages: {motoman_mh5_support: "${robots}/motoman-mh5/motoman_mh5_support"}, use_ros_package_path: false, density: 100}
  - id: lrmate_collision
    type: robot.model
    params: {urdf: "${robots}/fanuc-lrmate200ic/fanuc_lrmate200ic_support/urdf/lrmate200ic.urdf", geometry: collision, surface: collision, packages: {fanuc_lrmate200ic_support: "${robots}/fanuc-lrmate200ic/fanuc_lrmate200ic_support"}, use_ros_package_path: false, density: 100}
  - id: lrmate_visual
    type: robot.model
    params: {urdf: "${robots}/fanuc-lrmate200ic/fanuc_lrmate200ic_support/urdf/lrmate200ic.urdf", geometry: visual, packages: {fanuc_lrmate200ic_support: "${robots}/fanuc-lrmate200ic/fanuc_lrmate200ic_support"}, use_ros_package_path: false, density: 100}
  - id: jaco_collision
    type: robot.model
    params: {urdf: "${robots}/example-robot-data/robots/kinova_description/robots/kinova.urdf", geometry: collision, surface: collision, packages: {example-robot-data: "${robots}/example-robot-data"}, use_ros_package_path: false, density: 100}
  - id: jaco_visual
    type: robot.model
    params: {urdf: "${robots}/example-robot-data/robots/kinova_description/robots/kinova.urdf", geometry: visual, packages: {example-robot-data: "${robots}/example-robot-data"}, use_ros_package_path: false, density: 100}
  - id: ur3e_collision
    type: robot.model
    params: {urdf: "${robots}/drake-ur3e/drake_models/ur_description/urdf/ur3e_cylinders_collision.urdf", geometry: collision, surface: collision, packages: {drake_models: "${robots}/drake-ur3e/drake_models"}, use_ros_package_path: false, density: 100}
  - id: ur3e_visual
    type: robot.model
    params: {urdf: "${robots}/drake-ur3e/drake_models/ur_description/urdf/ur3e_cylinders_collision.urdf", geometry: visual, packages: {drake_models: "${robots}/drake-ur3e/drake_models"}, use_ros_package_path: false, density: 100}
