setup: eye_to_hand
camera_info: camera.yaml
target: {type: apriltag, family: tag36h11, size: 0.048, id: 0}
views:
  - image: a.png
    translation: [1, 2, 3]
    rotation_vector: [0, 0, 1.5]
