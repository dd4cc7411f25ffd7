setup: eye_in_hand
camera_info: camera.yaml
target: {type: chessboard, cols: 9, rows: 6, square_size: 0.0236}
views:
  - image: img1.png
    translation: [0.1, 0.2, 0.3]
    rotation_vector: [0.01, 0.02, 0.03]
  - image: img2.png
    translation: [0.2, 0.1, 0.3]
    quaternion: [0, 0, 0, 1]
