/**/pub:
  ros__parameters:
    seeed: 3
/**:
  ros__parameters:
    framee_id: camera
/**/pubb:
  ros__parameters:
    seed: 3
