# NAO v6 joint limits (rad) and the motors' no-load speeds (rad/s), in LoLA order.
# Source: ../shared/nao-v6-facts.md §4 (B-Human jointLimits.cfg, NAO V5 URDF <limit> tags).
# Every one of the 25 joints must be listed; a missing or inverted entry stops start-up.
joints:
  HeadYaw:        {min_rad: -2.0857, max_rad: 2.0857, speed_radps: 8.27}
  HeadPitch:      {min_rad: -0.6720, max_rad: 0.5149, speed_radps: 7.19}
  LShoulderPitch: {min_rad: -2.0857, max_rad: 2.0857, speed_radps: 8.27}
  LShoulderRoll:  {min_rad: -0.3142, max_rad: 1.3265, speed_radps: 7.19}
  LElbowYaw:      {min_rad: -2.0857, max_rad: 2.0857, speed_radps: 8.27}
  LElbowRoll:     {min_rad: -1.5446, max_rad: -0.0349, speed_radps: 7.19}
  LWristYaw:      {min_rad: -1.8238, max_rad: 1.8238, speed_radps: 24.6}
  LHipYawPitch:   {min_rad: -1.1453, max_rad: 0.7407, speed_radps: 4.16}
  LHipRoll:       {min_rad: -0.3794, max_rad: 0.7905, speed_radps: 4.16}
  LHipPitch:      {min_rad: -1.5359, max_rad: 0.4840, speed_radps: 6.40}
  LKneePitch:     {min_rad: -0.0923, max_rad: 2.1125, speed_radps: 6.40}
  LAnklePitch:    {min_rad: -1.1894, max_rad: 0.9226, speed_radps: 6.40}
  LAnkleRoll:     {min_rad: -0.3978, max_rad: 0.7690, speed_radps: 4.16}
  RHipRoll:       {min_rad: -0.7905, max_rad: 0.3794, speed_radps: 4.16}
  RHipPitch:      {min_rad: -1.5359, max_rad: 0.4840, speed_radps: 6.40}
  RKneePitch:     {min_rad: -0.1030, max_rad: 2.1201, speed_radps: 6.40}
  RAnklePitch:    {min_rad: -1.1863, max_rad: 0.9320, speed_radps: 6.40}
  RAnkleRoll:     {min_rad: -0.7690, max_rad: 0.3979, speed_radps: 4.16}
  RShoulderPitch: {min_rad: -2.0857, max_rad: 2.0857, speed_radps: 8.27}
  RShoulderRoll:  {min_rad: -1.3265, max_rad: 0.3142, speed_radps: 7.19}
  RElbowYaw:      {min_rad: -2.0857, max_rad: 2.0857, speed_radps: 8.27}
  RElbowRoll:     {min_rad: 0.0349, max_rad: 1.5446, speed_radps: 7.19}
  RWristYaw:      {min_rad: -1.8238, max_rad: 1.8238, speed_radps: 24.6}
  LHand:          {min_rad: 0.0, max_rad: 1.0, speed_radps: 8.33}
  RHand:          {min_rad: 0.0, max_rad: 1.0, speed_radps: 8.33}
