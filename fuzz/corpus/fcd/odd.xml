<fcd-export><timestep time="1e1"><vehicle speed="2" odometer="7" y="1e1" id="v&amp;1" x="0.125"/><person id="p"/></timestep><timestep time="10.1"/></fcd-export>
