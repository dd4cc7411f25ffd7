/**/echo:
  ros__parameters:
    prefx: "X-"
