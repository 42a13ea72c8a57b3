import numpy as np, math, sys
model = sys.argv[1] if len(sys.argv)>1 else 'hertz'
Y=[None,5.e6,2.e7]; nu=[None,0.45,0.3]
E=[[None]*3,[None,0.9,0.7],[None,0.7,0.5]]
rad=[0.008*0.5,0.005*0.5]; rho=[2500.,7800.]; typ=[1,2]
m=[4.0*math.pi/3.0*rr*rr*rr*rh for rr,rh in zip(rad,rho)]
dt=1.0e-6; dtf=0.5*dt
x=[np.array([-0.006,0.,0.]),np.array([0.006,0.,0.])]
v=[np.array([0.8,0.,0.]),np.array([-0.5,0.,0.])]
w=[np.zeros(3),np.zeros(3)]
it,jt=1,2
Yeff=1./((1.-pow(nu[it],2.))/Y[it]+(1.-pow(nu[jt],2.))/Y[jt])
Geff=1./(2.*(2.-nu[it])*(1.+nu[it])/Y[it]+2.*(2.-nu[jt])*(1.+nu[jt])/Y[jt])
lne=math.log(E[it][jt]); beta=lne/math.sqrt(pow(lne,2.)+pow(math.pi,2.))
s56=0.91287092917527685576161630466800355658790782499663875
charVel=1.0
MU=[[None]*3,[None,0.5,0.4],[None,0.4,0.3]]
shear=np.zeros(3)
t=[np.zeros(3),np.zeros(3)]
def force(upd=True):
    global t
    f=[np.zeros(3),np.zeros(3)]; t=[np.zeros(3),np.zeros(3)]
    d = x[0]-x[1]
    rsq = d[0]*d[0]+d[1]*d[1]+d[2]*d[2]
    ri,rj=rad; radsum=ri+rj
    if rsq < radsum*radsum:
        rr=math.sqrt(rsq); rinv=1.0/rr
        en=d*rinv
        mi,mj=m; meff=mi*mj/(mi+mj)
        vr=v[0]-v[1]
        vn=vr[0]*en[0]+vr[1]*en[1]+vr[2]*en[2]
        deltan=radsum-rr
        reff=ri*rj/(ri+rj)
        if model=='hertz':
            sqrtval=math.sqrt(reff*deltan)
            Sn=2.*Yeff*sqrtval
            kn=4./3.*Yeff*sqrtval
            gamman=-2.*s56*beta*math.sqrt(Sn*meff)
        else:
            sqrtval=math.sqrt(reff)
            kn=16./15.*sqrtval*(Yeff)*pow(15.*meff*charVel*charVel/(16.*sqrtval*Yeff),0.2)
            L2=lne*lne
            gamman=math.sqrt(4.*meff*kn*L2/(L2+math.pi*math.pi))
        Fn=-gamman*vn + kn*deltan
        if model=='hertz':
            St=8.*Geff*sqrtval; kt=St
            gammat=-2.*s56*beta*math.sqrt(St*meff)
        else:
            kt=kn; gammat=gamman
        dF=np.array([Fn*en[0],Fn*en[1],Fn*en[2]])
        # tangential history
        global shear
        vt=vr-vn*en
        cri=ri-0.5*deltan; crj=rj-0.5*deltan
        wr=(cri*w[0]+crj*w[1])*rinv
        vtr=np.array([vt[0]-(d[2]*wr[1]-d[1]*wr[2]),vt[1]-(d[0]*wr[2]-d[2]*wr[0]),vt[2]-(d[1]*wr[0]-d[0]*wr[1])])
        if upd:
            shear=shear+vtr*dt
            rsht=shear[0]*en[0]+shear[1]*en[1]+shear[2]*en[2]
            shear=shear-rsht*en
        shrmag=math.sqrt(shear@shear)
        Ft=-(kt*shear)
        xmu=MU[it][jt]
        if kt*shrmag > xmu*abs(Fn):
            if shrmag!=0.0:
                Ft=Ft*(xmu*abs(Fn)/(kt*shrmag))
                if upd: shear=-Ft/kt
            else: Ft=np.zeros(3)
        else:
            Ft=Ft-gammat*vtr
        tor=np.array([en[1]*Ft[2]-en[2]*Ft[1],en[2]*Ft[0]-en[0]*Ft[2],en[0]*Ft[1]-en[1]*Ft[0]])
        dFi=dF+Ft; dFj=-dF+(-Ft)
        f[0]=f[0]+dFi; f[1]=f[1]+dFj
        t[0]=t[0]-cri*tor; t[1]=t[1]-crj*tor
    else:
        shear=np.zeros(3)
    return f
f=force(False)
out={0:[(x[i][0],v[i][0],f[i][0]) for i in range(2)]}
for n in range(1,8001):
    for i in range(2):
        v[i]=v[i]+dtf/m[i]*f[i]; x[i]=x[i]+dt*v[i]; w[i]=w[i]+(dtf/0.4)/(rad[i]*rad[i]*m[i])*t[i]
    f=force()
    for i in range(2):
        v[i]=v[i]+dtf/m[i]*f[i]; w[i]=w[i]+(dtf/0.4)/(rad[i]*rad[i]*m[i])*t[i]
    if n%20==0: out[n]=[(x[i][0],v[i][0],f[i][0]) for i in range(2)]
ref={}
for blk in open(f'/work/shared/regression/head_on_{model}/dump.head_on_{model}.hp').read().split('ITEM: TIMESTEP\n')[1:]:
    ln=blk.split('\n'); step=int(ln[0])
    for l in ln[8:10]:
        p=l.split(); ref[(step,int(p[0]))]=[float(s) for s in p[1:4]]
mx=0;worst=None; mxf=0
for (s,i),vals in ref.items():
    for k in range(3):
        a=out[s][i-1][k]; b=vals[k]
        if b==0 and a==0: continue
        e_=abs(a-b)/max(abs(b),1e-300)
        if k<2 and e_>mx: mx=e_;worst=(s,i,k,a,b)
        if k==2 and abs(b)>1e-12: mxf=max(mxf,e_)
print(model,'max rel err x,vx',mx,worst,' fx(nonzero)',mxf)
print(out[8000], ref[(8000,1)],ref[(8000,2)])
lst=[]
for (s,i),vals in ref.items():
    a=out[s][i-1][2]; b=vals[2]
    if a!=b: lst.append((s,i,a,b,abs(a-b)/abs(b)))
lst.sort(key=lambda t:-t[4]); print(len(lst)); print(lst[:6])
