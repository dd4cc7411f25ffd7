/echo:
  ros__parameters:
    prefix: "hello:"
    prefx: "typo on line 4"
